#include "capture_editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/region_placement.h"

namespace airbrush::studio {
namespace {

constexpr float kPainting = 360.0f, kDisk = 300.0f, kPick = 9.0f;

glm::vec3 disk_point_to_normal(glm::vec2 d) {
  if (glm::length(d) > 0.995f) d *= 0.995f / glm::length(d);
  return disk_to_normal(Parameterization::orthographic, d);
}

// The disk point of a target normal, as drawn in the editor.
glm::vec2 normal_to_point(const glm::vec3& n) {
  return normal_to_disk(Parameterization::orthographic, n);
}

// Scales or turns the spherical triangle about its centre.
void transform(Region& r, float scale, float angle) {
  glm::vec2 p[3], c(0.0f);
  for (int k = 0; k < 3; ++k) c += (p[k] = normal_to_point(r.target[k])) / 3.0f;
  for (int k = 0; k < 3; ++k) {
    const glm::vec2 d = (p[k] - c) * scale;
    r.target[k] = disk_point_to_normal(c + glm::vec2(std::cos(angle) * d.x - std::sin(angle) * d.y,
                                                     std::sin(angle) * d.x + std::cos(angle) * d.y));
  }
}

glm::vec2 vec(ImVec2 v) {
  return {v.x, v.y};
}

}  // namespace

struct CaptureEditor::Frame {
  glm::vec2 art_origin;
  float scale;  ///< screen pixels a painting pixel
  glm::vec2 disk_centre;
  bool art_hovered, disk_hovered;

  ImVec2 art_screen(glm::vec2 px) const {
    return ImVec2(art_origin.x + px.x * scale, art_origin.y + px.y * scale);
  }
  glm::vec2 art_point(glm::vec2 s) const { return (s - art_origin) / scale; }
  ImVec2 disk_screen(const glm::vec3& n) const {
    const glm::vec2 d = normal_to_point(n);
    return ImVec2(disk_centre.x + d.x * kDisk / 2, disk_centre.y - d.y * kDisk / 2);
  }
  glm::vec2 disk_point(glm::vec2 s) const {
    return glm::vec2(s.x - disk_centre.x, disk_centre.y - s.y) / (kDisk / 2);
  }
};

float CaptureEditor::height() const {
  return height_ > 0.0f ? height_ : ImGui::GetFrameHeight();
}

void CaptureEditor::add_region(StudioDocument& doc, const Painting& painting,
                               const std::array<glm::vec2, 3>& source) {
  Region r;
  r.source = source;
  // Where its brightness belongs under the key light, so a first capture already reads as lit.
  const LightnessRange& range = painting.lightness;
  const float relative = (triangle_lightness(painting.art, source) - range.dark) / (range.light - range.dark);
  r.target = place_by_lightness(relative, doc.look.light, doc.regions.size());
  doc.regions.push_back(r);
  selected_region_ = static_cast<int>(doc.regions.size()) - 1;
  doc.look.source = ShadingSource::regions;
}

void CaptureEditor::draw(StudioDocument& doc, const Painting& painting, const PreviewTexture& map,
                         const ScreenLayout& layout, StudioLayout& remembered) {
  // Its bottom edge on the status bar, its width the viewport's; the user sets its height by its top edge,
  // and the viewport takes the rest.
  const ScreenRect& at = layout.capture;
  ImGui::SetNextWindowPos(ImVec2(at.x, at.y + at.height), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(at.width, 0), ImVec2(at.width, layout.capture_tallest));
  ImGui::SetNextWindowSize(ImVec2(at.width, std::min(remembered.capture_height, layout.capture_tallest)),
                           ImGuiCond_Appearing);
  // Folded away until there is a painting to capture from.
  if (painting.path != opened_for_) ImGui::SetNextWindowCollapsed(painting.empty(), ImGuiCond_Always);
  opened_for_ = painting.path;
  ImGui::Begin("Capture", nullptr, ImGuiWindowFlags_NoMove);
  height_ = ImGui::GetWindowSize().y;
  if (!ImGui::IsWindowCollapsed()) remembered.capture_height = ImGui::GetWindowSize().y;
  if (painting.empty()) {
    ImGui::TextWrapped(
        "Open a painting (File > Open painting, or drop it on the window) to capture a shading model.");
    ImGui::End();
    return;
  }
  draw_toolbar(doc);
  Frame f{};
  // The painting, fitted into a square; the disk beside it.
  f.scale = kPainting / static_cast<float>(std::max(painting.art.width, painting.art.height));
  f.art_origin = vec(ImGui::GetCursorScreenPos());
  ImGui::Image(painting.texture.imgui_id(),
               ImVec2(painting.art.width * f.scale, painting.art.height * f.scale));
  f.art_hovered = ImGui::IsItemHovered();
  ImGui::SameLine();
  f.disk_centre = vec(ImGui::GetCursorScreenPos()) + glm::vec2(kDisk / 2);
  ImGui::Image(map.imgui_id(), ImVec2(kDisk, kDisk));
  f.disk_hovered = ImGui::IsItemHovered();
  draw_outlines(doc, f);
  handle_mouse(doc, painting, f);
  ImGui::End();
}

void CaptureEditor::draw_toolbar(StudioDocument& doc) {
  if (ImGui::Button(pending_points_ ? "click 3 points on the painting..." : "add triangle"))
    pending_points_ = 3;
  ImGui::SameLine();
  if (selected_region_ < 0 || selected_region_ >= static_cast<int>(doc.regions.size())) return;
  Region& r = doc.regions[selected_region_];
  if (ImGui::Button("delete")) {
    doc.regions.erase(doc.regions.begin() + selected_region_);
    selected_region_ = -1;
    return;
  }
  ImGui::SameLine();
  bool planar = r.mapping == RegionMapping::planar;
  if (ImGui::Checkbox("planar", &planar))
    r.mapping = planar ? RegionMapping::planar : RegionMapping::spherical;
  ImGui::SameLine();
  if (ImGui::Button("rotate order")) r.rotate = (r.rotate + 1) % 3;
  ImGui::SameLine();
  ImGui::Checkbox("flip", &r.flip);
  ImGui::SameLine();
  if (ImGui::Button("bigger")) transform(r, 1.15f, 0.0f);
  ImGui::SameLine();
  if (ImGui::Button("smaller")) transform(r, 1.0f / 1.15f, 0.0f);
  ImGui::SameLine();
  if (ImGui::Button("turn")) transform(r, 1.0f, 0.26f);
}

void CaptureEditor::draw_outlines(const StudioDocument& doc, const Frame& f) const {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCircle(ImVec2(f.disk_centre.x, f.disk_centre.y), kDisk / 2, IM_COL32(60, 40, 40, 255), 64);
  // The spherical triangles as arcs, drawn through points along each edge.
  for (std::size_t i = 0; i < doc.regions.size(); ++i) {
    const Region& r = doc.regions[i];
    const ImU32 col =
        static_cast<int>(i) == selected_region_ ? IM_COL32(255, 80, 40, 255) : IM_COL32(40, 90, 255, 255);
    for (int k = 0; k < 3; ++k) {
      dl->AddLine(f.art_screen(r.source[k]), f.art_screen(r.source[(k + 1) % 3]), col, 2.0f);
      dl->AddCircleFilled(f.art_screen(r.source[k]), 4.0f, col);
      const glm::vec3 a = r.target[r.target_of(k)], b = r.target[r.target_of((k + 1) % 3)];
      for (int s = 0; s < 12; ++s)
        dl->AddLine(f.disk_screen(glm::normalize(glm::mix(a, b, s / 12.0f))),
                    f.disk_screen(glm::normalize(glm::mix(a, b, (s + 1) / 12.0f))), col, 2.0f);
      dl->AddCircleFilled(f.disk_screen(r.target[r.target_of(k)]), 4.0f, col);
    }
  }
  for (int k = 0; k < 3 - pending_points_; ++k)
    dl->AddCircleFilled(f.art_screen(pending_[k]), 4.0f, IM_COL32(255, 200, 0, 255));
}

void CaptureEditor::handle_mouse(StudioDocument& doc, const Painting& painting, const Frame& f) {
  const ImGuiIO& io = ImGui::GetIO();
  const glm::vec2 m = vec(io.MousePos);
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && (f.art_hovered || f.disk_hovered)) {
    if (pending_points_ > 0 && f.art_hovered) {
      pending_[3 - pending_points_] = f.art_point(m);
      if (--pending_points_ == 0) add_region(doc, painting, pending_);
    } else {
      float best = kPick;
      for (std::size_t i = 0; i < doc.regions.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          const glm::vec2 p = vec(f.art_hovered ? f.art_screen(doc.regions[i].source[k])
                                                : f.disk_screen(doc.regions[i].target[k]));
          if (glm::distance(p, m) < best) best = glm::distance(p, m), drag_region_ = int(i), drag_vertex_ = k;
        }
      if (drag_region_ >= 0) {
        selected_region_ = drag_region_;
        drag_on_disk_ = f.disk_hovered;
        drag_whole_ = io.KeyShift;
        drag_last_ = m;
      }
    }
  }
  if (drag_region_ < 0 || drag_region_ >= static_cast<int>(doc.regions.size()) ||
      !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    drag_region_ = -1;
    return;
  }
  Region& r = doc.regions[drag_region_];
  if (drag_on_disk_ && drag_whole_) {
    const glm::vec2 delta = f.disk_point(m) - f.disk_point(drag_last_);
    for (auto& t : r.target) t = disk_point_to_normal(normal_to_point(t) + delta);
  } else if (drag_on_disk_) {
    r.target[drag_vertex_] = disk_point_to_normal(f.disk_point(m));
  } else if (drag_whole_) {
    const glm::vec2 delta = f.art_point(m) - f.art_point(drag_last_);
    for (auto& s : r.source) s += delta;
  } else {
    r.source[drag_vertex_] = f.art_point(m);
  }
  drag_last_ = m;
}

}  // namespace airbrush::studio
