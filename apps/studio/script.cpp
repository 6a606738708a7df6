#include "script.h"

#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/shading/lit_sphere.h"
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

Region& region(StudioDocument& doc, const std::string& t) {
  const int i = std::stoi(t);
  if (i < 0 || i >= static_cast<int>(doc.regions.size())) throw Error("script", "no triangle " + t);
  return doc.regions[i];
}

}  // namespace

ScriptRunner::ScriptRunner(const std::string& path) : path_(path) {
  if (path.empty()) return;
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot read the script", Error::Kind::cannot_read);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') lines_.push_back(line);
}

bool ScriptRunner::step(StudioApp& app) {
  if (app.recording()) return true;  // the next action waits for the recording to end
  if (next_ >= lines_.size()) return false;
  const std::string line = lines_[next_++];
  if (line == "quit") return false;
  try {
    run(app, line);
  } catch (const std::exception& e) {
    app.show_error(path_ + ": line " + std::to_string(next_) + ": " + e.what());
  }
  if (!app.error().empty()) {
    app.set_exit_code(2);
    return false;
  }
  return true;
}

void ScriptRunner::run(StudioApp& app, const std::string& line) {
  std::istringstream in(line);
  std::string verb, a, b, c;
  in >> verb >> a >> b >> c;
  StudioDocument& doc = app.document();
  if (verb == "open_mesh") {
    app.open_mesh(a);
  } else if (verb == "open_painting") {
    app.open_painting(a);
  } else if (verb == "open_look") {
    app.open_look(a);
  } else if (verb == "source") {
    doc.look.source = kShadingSourceNames.parse(a, "source");
  } else if (verb == "add_triangle") {
    app.add_region({parse_pair(a), parse_pair(b), parse_pair(c)});
  } else if (verb == "move_target") {
    glm::vec2 d = parse_pair(c);
    if (glm::length(d) > 0.995f) d *= 0.995f / glm::length(d);
    region(doc, a).target[std::stoi(b) % 3] = disk_to_normal(Parameterization::orthographic, d);
  } else if (verb == "move_source") {
    region(doc, a).source[std::stoi(b) % 3] = parse_pair(c);
  } else if (verb == "click") {
    app.click(parse_pair(a));
  } else if (verb == "select_part") {
    app.select_part(a == "-" ? "" : a);
  } else if (verb == "show_part") {
    app.show_part(a, b != "off");
  } else if (verb == "set") {
    const std::string value = line.substr(line.find(a) + a.size());
    app.set_look_value(a, parse_json_text(value, "set " + a));
  } else if (verb == "drop") {
    app.open_dropped(a, parse_pair(b));
  } else if (verb == "undo") {
    app.undo();
  } else if (verb == "redo") {
    app.redo();
  } else if (verb == "save_look") {
    app.save_look_to(a);
  } else if (verb == "save_map") {
    app.save_map_to(a);
  } else if (verb == "export") {
    const auto x = b.find('x');
    app.export_render(a, std::stoi(b.substr(0, x)), std::stoi(b.substr(x + 1)));
  } else if (verb == "record") {  // record PATH FRAMES WxH
    const auto x = c.find('x');
    if (b.empty() || x == std::string::npos) throw Error(path_, "record PATH FRAMES WxH");
    app.record_turntable(a, std::stoi(b), std::stoi(c.substr(0, x)), std::stoi(c.substr(x + 1)));
  } else if (verb == "screenshot") {
    app.save_screenshot(a);
  } else {
    throw Error(path_, "unknown action '" + verb + "'");
  }
}

}  // namespace airbrush::studio
