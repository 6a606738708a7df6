#include "viewport.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/geometry/simplify.h"

namespace airbrush::studio {

Viewport::Viewport()
    : portrait_(std::make_unique<PortraitRenderer>(PortraitContext::caller)),
      stand_in_portrait_(std::make_unique<PortraitRenderer>(PortraitContext::caller)) {}

void Viewport::set_mesh(std::shared_ptr<const MeshData> mesh) {
  mesh_ = std::move(mesh);
  stand_in_.reset();
  // On llvmpipe a frame costs about 0.8 ms per thousand faces: the dragon's 871k take 0.7 s, its stand-in
  // under 0.1 s.
  if (mesh_->topology().face_count() > kStandInAboveFaces)
    stand_in_ = make_mesh_data(build_topology(simplified_mesh(mesh_->topology(), kStandInFaces)));
  shown_.reset();
  view.frame_all();
}

PortraitRequest Viewport::request(int width, int height) const {
  PortraitRequest request;
  request.width = std::max(width, 1), request.height = std::max(height, 1);
  CameraParams& cp = request.camera;
  cp.orthographic = view.orthographic;
  cp.view_dir = view.rotation * glm::vec3(0, 0, -1);
  cp.up = view.rotation * glm::vec3(0, 1, 0);
  request.zoom = view.zoom, request.pan = view.pan;
  // Framed as the CLI frames the figure: by the parts the look shows. The stand-in as the mesh it stands in
  // for, so the view does not jump when one replaces the other.
  if (drew_stand_in_ && shown_) request.framed_to = shown_->frame_bounds();
  request.method = view.line_method;
  return request;
}

void Viewport::draw(const Look& look, GivenMap map, const ScreenRect& where, int window_height, bool busy) {
  drew_stand_in_ = stand_in_ && busy && shown_;
  drawn_in_ = where;
  PortraitRequest r = request(static_cast<int>(where.width), static_cast<int>(where.height));
  r.part_ids = !drew_stand_in_ && mesh_->topology().parts.size() > 1;
  const int gl_y = window_height - static_cast<int>(where.y + where.height);  // GL counts from the bottom
  (drew_stand_in_ ? *stand_in_portrait_ : *portrait_)
      .render_to(drew_stand_in_ ? stand_in_ : mesh_, look, r, 0, static_cast<int>(where.x), gl_y, background,
                 map);
  if (!drew_stand_in_) shown_ = portrait_->shown_mesh();
}

std::optional<glm::vec2> Viewport::handle_mouse() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return std::nullopt;
  const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  const float side = std::max(std::min(io.DisplaySize.x, io.DisplaySize.y), 1.0f);
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && glm::length(delta) > 0.0f) {
    // Trackball: turn about the screen axis perpendicular to the drag.
    const float angle = glm::length(delta) / side * 3.14159f;
    const glm::vec3 axis = glm::normalize(glm::vec3(-delta.y, -delta.x, 0.0f));
    view.rotation = glm::normalize(view.rotation * glm::angleAxis(angle, axis));
  }
  if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
    view.pan += glm::vec2(-delta.x, delta.y) * (2.0f / side) / view.zoom;
  if (io.MouseWheel != 0.0f) view.zoom = std::clamp(view.zoom * std::pow(1.1f, io.MouseWheel), 0.1f, 20.0f);
  // A click: released where it was pressed (Dear ImGui's drag threshold), not a turn.
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] <= io.MouseDragThreshold * io.MouseDragThreshold)
    return glm::vec2(io.MousePos.x, io.MousePos.y);
  return std::nullopt;
}

std::optional<std::size_t> Viewport::part_at(glm::vec2 at) const {
  if (drew_stand_in_ || !drawn_in_.contains(at.x, at.y)) return std::nullopt;
  const int w = static_cast<int>(drawn_in_.width), h = static_cast<int>(drawn_in_.height);
  const std::vector<std::uint32_t> ids = portrait_->part_ids();
  if (ids.size() != std::size_t(w) * h) {
    // A figure of one part keeps no id buffer: what is under the point is that part or nothing.
    return std::nullopt;
  }
  const int x = static_cast<int>(at.x - drawn_in_.x), y = static_cast<int>(at.y - drawn_in_.y);
  const std::uint32_t id = ids[std::size_t(y) * w + x];
  if (id == 0) return std::nullopt;
  return id - 1;
}

}  // namespace airbrush::studio
