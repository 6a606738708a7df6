// The capture editor (the paper's interface): triangles picked on a painting, placed on the hemisphere.
//
// Left, the painting: click three points to add a triangle; drag a corner to move it, or shift-drag to move
// the whole triangle. Right, the hemisphere as an orthographic disk over the current map: the same on the
// spherical triangles. A new triangle is placed by its brightness under the key light (region_placement.h).
// The map is rebuilt while you drag.
#include <epoxy/gl.h>
// after epoxy, which must come before any GL header
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "studio_app.h"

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

}  // namespace

void StudioApp::add_region(const std::array<glm::vec2, 3>& source) {
  Region r;
  r.source = source;
  // Where its brightness belongs under the key light, so a first capture already reads as lit.
  const float relative =
      (triangle_lightness(art_, source) - art_lightness_.dark) / (art_lightness_.light - art_lightness_.dark);
  r.target = place_by_lightness(relative, doc_.look.light, doc_.regions.size());
  doc_.regions.push_back(r);
  selected_region_ = static_cast<int>(doc_.regions.size()) - 1;
  doc_.look.source = ShadingSource::regions;
}

void StudioApp::draw_capture_editor() {
  // Docked under the viewport, between the panels: its bottom edge on the status bar, its width the
  // viewport's; the user sets its height by its top edge, and the viewport takes the rest.
  int w = 1, h = 1;
  glfwGetFramebufferSize(window_, &w, &h);
  const float width = static_cast<float>(std::max(w - kLeftPanel - kRightPanel, 16));
  const float tallest = std::max(140.0f, 0.75f * static_cast<float>(h - kMenuBar - kStatusBar));
  ImGui::SetNextWindowPos(ImVec2(float(kLeftPanel), float(h - kStatusBar)), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, tallest));
  ImGui::SetNextWindowSize(ImVec2(width, std::min(layout_.capture_height, tallest)), ImGuiCond_Appearing);
  // Folded away until there is a painting to capture from.
  if (art_loaded_ != capture_opened_for_) ImGui::SetNextWindowCollapsed(art_.empty(), ImGuiCond_Always);
  capture_opened_for_ = art_loaded_;
  ImGui::Begin("Capture", nullptr, ImGuiWindowFlags_NoMove);
  capture_height_ = static_cast<int>(ImGui::GetWindowSize().y);
  if (!ImGui::IsWindowCollapsed()) layout_.capture_height = ImGui::GetWindowSize().y;
  if (art_.empty()) {
    ImGui::TextWrapped(
        "Open a painting (File > Open painting, or drop it on the window) to capture a shading model.");
    ImGui::End();
    return;
  }
  if (ImGui::Button(pending_points_ ? "click 3 points on the painting..." : "add triangle"))
    pending_points_ = 3;
  ImGui::SameLine();
  if (selected_region_ >= 0 && selected_region_ < static_cast<int>(doc_.regions.size())) {
    Region& r = doc_.regions[selected_region_];
    if (ImGui::Button("delete")) {
      doc_.regions.erase(doc_.regions.begin() + selected_region_);
      selected_region_ = -1;
    } else {
      ImGui::SameLine();
      bool planar = r.mapping == RegionMapping::planar;
      if (ImGui::Checkbox("planar", &planar))
        r.mapping = planar ? RegionMapping::planar : RegionMapping::spherical;
      ImGui::SameLine();
      if (ImGui::Button("rotate order")) r.rotate = (r.rotate + 1) % 3;
      ImGui::SameLine();
      ImGui::Checkbox("flip", &r.flip);
      // Scale or turn the spherical triangle about its centre.
      auto transform = [&](float scale, float angle) {
        glm::vec2 p[3], c(0.0f);
        for (int k = 0; k < 3; ++k) c += (p[k] = normal_to_point(r.target[k])) / 3.0f;
        for (int k = 0; k < 3; ++k) {
          const glm::vec2 d = (p[k] - c) * scale;
          r.target[k] = disk_point_to_normal(c + glm::vec2(std::cos(angle) * d.x - std::sin(angle) * d.y,
                                                           std::sin(angle) * d.x + std::cos(angle) * d.y));
        }
      };
      ImGui::SameLine();
      if (ImGui::Button("bigger")) transform(1.15f, 0.0f);
      ImGui::SameLine();
      if (ImGui::Button("smaller")) transform(1.0f / 1.15f, 0.0f);
      ImGui::SameLine();
      if (ImGui::Button("turn")) transform(1.0f, 0.26f);
    }
  }
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* dl = ImGui::GetWindowDrawList();

  // The painting, fitted into a square.
  const float scale = kPainting / static_cast<float>(std::max(art_.width, art_.height));
  const ImVec2 art_origin = ImGui::GetCursorScreenPos();
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(art_preview_)),
               ImVec2(art_.width * scale, art_.height * scale));
  const bool art_hovered = ImGui::IsItemHovered();
  auto to_screen = [&](glm::vec2 px) {
    return ImVec2(art_origin.x + px.x * scale, art_origin.y + px.y * scale);
  };
  auto to_art = [&](ImVec2 s) {
    return glm::vec2((s.x - art_origin.x) / scale, (s.y - art_origin.y) / scale);
  };
  ImGui::SameLine();
  const ImVec2 disk_origin = ImGui::GetCursorScreenPos();
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(map_preview_)), ImVec2(kDisk, kDisk));
  const bool disk_hovered = ImGui::IsItemHovered();
  const ImVec2 dc(disk_origin.x + kDisk / 2, disk_origin.y + kDisk / 2);
  auto disk_screen = [&](const glm::vec3& n) {
    const glm::vec2 d = normal_to_point(n);
    return ImVec2(dc.x + d.x * kDisk / 2, dc.y - d.y * kDisk / 2);
  };
  auto disk_of = [&](ImVec2 s) { return glm::vec2((s.x - dc.x) / (kDisk / 2), -(s.y - dc.y) / (kDisk / 2)); };
  dl->AddCircle(dc, kDisk / 2, IM_COL32(60, 40, 40, 255), 64);

  // Outlines; the spherical triangles as arcs, drawn through points along each edge.
  for (std::size_t i = 0; i < doc_.regions.size(); ++i) {
    const Region& r = doc_.regions[i];
    const ImU32 col =
        static_cast<int>(i) == selected_region_ ? IM_COL32(255, 80, 40, 255) : IM_COL32(40, 90, 255, 255);
    for (int k = 0; k < 3; ++k) {
      dl->AddLine(to_screen(r.source[k]), to_screen(r.source[(k + 1) % 3]), col, 2.0f);
      dl->AddCircleFilled(to_screen(r.source[k]), 4.0f, col);
      const glm::vec3 a = r.target[r.target_of(k)], b = r.target[r.target_of((k + 1) % 3)];
      for (int s = 0; s < 12; ++s)
        dl->AddLine(disk_screen(glm::normalize(glm::mix(a, b, s / 12.0f))),
                    disk_screen(glm::normalize(glm::mix(a, b, (s + 1) / 12.0f))), col, 2.0f);
      dl->AddCircleFilled(disk_screen(r.target[r.target_of(k)]), 4.0f, col);
    }
  }
  for (int k = 0; k < 3 - pending_points_; ++k)
    dl->AddCircleFilled(to_screen(pending_[k]), 4.0f, IM_COL32(255, 200, 0, 255));

  // Clicks and drags.
  const ImVec2 m = io.MousePos;
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && (art_hovered || disk_hovered)) {
    if (pending_points_ > 0 && art_hovered) {
      pending_[3 - pending_points_] = to_art(m);
      if (--pending_points_ == 0) {
        add_region({pending_[0], pending_[1], pending_[2]});
      }
    } else {
      float best = kPick;
      for (std::size_t i = 0; i < doc_.regions.size(); ++i)
        for (int k = 0; k < 3; ++k) {
          const ImVec2 p =
              art_hovered ? to_screen(doc_.regions[i].source[k]) : disk_screen(doc_.regions[i].target[k]);
          const float d = std::hypot(p.x - m.x, p.y - m.y);
          if (d < best) best = d, drag_region_ = static_cast<int>(i), drag_vertex_ = k;
        }
      if (drag_region_ >= 0) {
        selected_region_ = drag_region_;
        drag_on_disk_ = disk_hovered;
        drag_whole_ = io.KeyShift;
        drag_last_ = glm::vec2(m.x, m.y);
      }
    }
  }
  if (drag_region_ >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    Region& r = doc_.regions[drag_region_];
    if (drag_on_disk_) {
      if (drag_whole_) {
        const glm::vec2 delta = disk_of(m) - disk_of(ImVec2(drag_last_.x, drag_last_.y));
        for (auto& t : r.target) t = disk_point_to_normal(normal_to_point(t) + delta);
      } else {
        r.target[drag_vertex_] = disk_point_to_normal(disk_of(m));
      }
    } else {
      if (drag_whole_) {
        const glm::vec2 delta = to_art(m) - to_art(ImVec2(drag_last_.x, drag_last_.y));
        for (auto& s : r.source) s += delta;
      } else {
        r.source[drag_vertex_] = to_art(m);
      }
    }
    drag_last_ = glm::vec2(m.x, m.y);
  } else {
    drag_region_ = -1;
  }
  ImGui::End();
}

}  // namespace airbrush::studio
