// Scripted sessions (--script FILE), for tests and demos: one action a frame, through the same actions the
// menus and the capture editor use. Lines:
//   open_mesh PATH | open_painting PATH | open_look PATH | source palette|image|regions
//   add_triangle X,Y X,Y X,Y          a capture triangle with these corners on the painting (pixels)
//   move_target T K NX,NY             drag corner K of triangle T on the disk to the disk point (NX, NY)
//   move_source T K X,Y               drag corner K of triangle T on the painting
//   undo | redo | save_look PATH | save_map PATH | export PATH WxH | screenshot PATH | quit
#include <sstream>

#include "airbrush/core/error.h"
#include "studio_app.h"

namespace airbrush::studio {
namespace {

glm::vec2 parse_pair(const std::string& text) {
  std::istringstream in(text);
  glm::vec2 v;
  char comma = 0;
  if (!(in >> v.x >> comma >> v.y) || comma != ',') throw Error("script", "expected X,Y, got '" + text + "'");
  return v;
}

}  // namespace

bool StudioApp::run_script_step() {
  if (script_pos_ >= script_.size()) return false;
  const std::string line = script_[script_pos_++];
  std::istringstream in(line);
  std::string verb, a, b, c;
  in >> verb >> a >> b >> c;
  try {
    auto region = [&](const std::string& t) -> Region& {
      const int i = std::stoi(t);
      if (i < 0 || i >= static_cast<int>(doc_.regions.size())) throw Error("script", "no triangle " + t);
      return doc_.regions[i];
    };
    if (verb == "open_mesh")
      open_mesh(a);
    else if (verb == "open_painting")
      open_painting(a);
    else if (verb == "open_look")
      open_look(a);
    else if (verb == "source")
      doc_.look.source = a == "regions" ? ShadingSource::regions
                         : a == "image" ? ShadingSource::image
                                        : ShadingSource::palette;
    else if (verb == "add_triangle")
      add_region({parse_pair(a), parse_pair(b), parse_pair(c)});
    else if (verb == "move_target") {
      glm::vec2 d = parse_pair(c);
      if (glm::length(d) > 0.995f) d *= 0.995f / glm::length(d);
      region(a).target[std::stoi(b) % 3] = disk_to_normal(Parameterization::orthographic, d);
    } else if (verb == "move_source")
      region(a).source[std::stoi(b) % 3] = parse_pair(c);
    else if (verb == "undo")
      undo();
    else if (verb == "redo")
      redo();
    else if (verb == "save_look")
      save_look_to(a);
    else if (verb == "save_map")
      save_map_to(a);
    else if (verb == "export") {
      const auto x = b.find('x');
      export_render(a, std::stoi(b.substr(0, x)), std::stoi(b.substr(x + 1)));
    } else if (verb == "screenshot")
      take_screenshot(a);
    else if (verb == "quit")
      return false;
    else
      throw Error(options_.script, "unknown action '" + verb + "'");
  } catch (const std::exception& e) {
    set_error(std::string(options_.script) + ": line " + std::to_string(script_pos_) + ": " + e.what());
    exit_code_ = 2;
    return false;
  }
  if (!error_.empty()) exit_code_ = 2;
  return true;
}

}  // namespace airbrush::studio
