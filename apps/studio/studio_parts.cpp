// The studio's parts: the panels drawn over the selected part's look, picking in the viewport, the Parts
// panel's toggles as actions, and images dropped on a part.
#include <filesystem>

#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/part_rule_edit.h"
#include "studio_app.h"

namespace airbrush::studio {

const MeshPart* StudioApp::selected_part() const {
  const std::vector<MeshPart>& parts = viewport_.mesh()->topology().parts;
  const std::optional<std::size_t>& p = parts_panel_.selected;
  return p && *p < parts.size() ? &parts[*p] : nullptr;
}

const MeshPart& StudioApp::part_named(const std::string& name) const {
  for (const MeshPart& p : viewport_.mesh()->topology().parts)
    if (p.name == name) return p;
  throw Error(name, "no such part in " + session_.doc().mesh, Error::Kind::not_found);
}

void StudioApp::draw_panels(const ScreenLayout& layout) {
  StudioDocument& doc = session_.doc();
  const std::vector<MeshPart>& parts = viewport_.mesh()->topology().parts;
  parts_panel(doc.look, parts, parts_panel_, layout.parts);
  view_panel(doc.look, viewport_.view, viewport_.background, layout.view);
  const MeshPart* part = selected_part();
  if (!part) {
    shading_panel(doc, shading_panel_, painting_, map_.texture(), map_.specular_texture(), layout.shading,
                  "");
    lines_panel(doc.look, viewport_.view.line_method, layout.lines, "");
    return;
  }
  // The panels edit the part's look; what they change becomes the part's own rule (part_rule_edit.h).
  StudioDocument edited = doc;
  edited.look = look_of_part(doc.look, *part);
  const Look before = edited.look;
  reporting_errors([&] { part_map_.update(edited.look, doc.regions, painting_); });
  shading_panel(edited, shading_panel_, painting_, part_map_.texture(), part_map_.specular_texture(),
                layout.shading, part->name);
  lines_panel(edited.look, viewport_.view.line_method, layout.lines, part->name);
  if (!(edited.look == before)) set_part_look(doc.look, *part, edited.look, part_visible(doc.look, *part));
  doc.regions = std::move(edited.regions);  // the capture is the whole look's
  doc.art_path = edited.art_path;
}

void StudioApp::click(glm::vec2 at) {
  if (const std::optional<std::size_t> part = viewport_.part_at(at)) {
    parts_panel_.selected = part;
    parts_panel_.scroll_to_selected = true;
  } else if (viewport_.contains(at)) {
    parts_panel_.selected.reset();  // the background: the whole look again
  }
}

void StudioApp::select_part(const std::string& name) {
  if (name.empty()) {
    parts_panel_.selected.reset();
    return;
  }
  const MeshPart& part = part_named(name);
  parts_panel_.selected = static_cast<std::size_t>(&part - viewport_.mesh()->topology().parts.data());
  parts_panel_.scroll_to_selected = true;
}

void StudioApp::show_part(const std::string& name, bool shown) {
  const MeshPart& part = part_named(name);
  Look& look = session_.doc().look;
  set_part_look(look, part, look_of_part(look, part), shown);
}

void StudioApp::set_look_value(const std::string& pointer, const nlohmann::json& value) {
  Look& look = session_.doc().look;
  const MeshPart* part = selected_part();
  nlohmann::json edited = to_json(part ? look_of_part(look, *part) : look);
  const nlohmann::json::json_pointer at(pointer);  // throws for a pointer that is not one
  if (pointer.rfind("/parts", 0) == 0 || !edited.contains(at))
    throw Error(pointer, "no such key in the look (the keys are a look file's: /lines/ridge/width)",
                Error::Kind::bad_value);
  edited[at] = value;
  const Look read = parse_look(edited, pointer, "");
  if (part)
    set_part_look(look, *part, read, part_visible(look, *part));
  else
    look = read;
}

void StudioApp::open_dropped(const std::string& path, glm::vec2 at) {
  const std::optional<std::size_t> on = viewport_.part_at(at);
  if (file_kind(path) != FileKind::image || !on) return open_any(path);
  reporting_errors([&] {
    read_image(path);  // a file that is no image is an error now, not a blank part later
    const MeshPart& part = viewport_.mesh()->topology().parts[*on];
    Look& look = session_.doc().look;
    Look edited = look_of_part(look, part);
    edited.source = ShadingSource::image;
    std::error_code ec;
    edited.image_path = std::filesystem::absolute(path, ec).string();
    edited.image_circle.reset();  // found on the new image
    set_part_look(look, part, edited, part_visible(look, part));
    parts_panel_.selected = on;
    parts_panel_.scroll_to_selected = true;
    session_.remember_recent(path);
  });
}

}  // namespace airbrush::studio
