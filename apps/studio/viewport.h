// Viewport: the live portrait between the panels: the mesh, how the user looks at it (turned, zoomed,
// panned with the mouse), and the portraits that draw it in the window. For meshes over
// kStandInAboveFaces, a simplified stand-in is drawn while a mouse button is down (turning the view,
// dragging a capture triangle or a slider), so the viewport keeps up; the full mesh is drawn again on the
// first frame after the drag. Figures of several parts keep an id buffer, so a click finds its part.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "airbrush/lines/mesh_data.h"
#include "airbrush/render/portrait.h"
#include "layout.h"
#include "panels.h"

namespace airbrush::studio {

class Viewport {
 public:
  static constexpr std::size_t kStandInAboveFaces = 200000, kStandInFaces = 60000;

  Viewport();
  /// Shows `mesh` from now on, framed whole (its stand-in made if it is large).
  void set_mesh(std::shared_ptr<const MeshData> mesh);
  const std::shared_ptr<const MeshData>& mesh() const { return mesh_; }

  ViewState view;
  glm::vec3 background{0.956f, 0.933f, 0.902f};  ///< behind a look with a transparent background

  /// The view as a request for a `width` x `height` picture: the camera of `view`, the look's light,
  /// framed as the whole mesh is framed (so the stand-in does not jump).
  PortraitRequest request(int width, int height) const;
  /// Draws the portrait of `look` into the layout's viewport of the window (`window_height` tall): the
  /// stand-in while `busy`. Throws Error.
  void draw(const Look& look, GivenMap map, const ScreenRect& where, int window_height, bool busy);
  /// Turns, pans and zooms the view by the mouse when no panel has it. Returns the point of a click that
  /// did not turn the view (window pixels), where a part may be picked.
  std::optional<glm::vec2> handle_mouse();
  /// The part (an index into the mesh's parts) drawn at window point `at` in the last frame, or none (the
  /// background, or the stand-in drawn).
  std::optional<std::size_t> part_at(glm::vec2 at) const;
  /// Whether window point `at` is in the viewport as last drawn.
  bool contains(glm::vec2 at) const { return drawn_in_.contains(at.x, at.y); }

  /// The portrait that draws the full mesh (exports render through it too), and the last frame's.
  PortraitRenderer& portrait() { return *portrait_; }
  const FrameStats& stats() const { return (drew_stand_in_ ? stand_in_portrait_ : portrait_)->stats(); }
  /// The stand-in drawn last frame, or null.
  const MeshData* stand_in_drawn() const { return drew_stand_in_ ? stand_in_.get() : nullptr; }

 private:
  std::shared_ptr<const MeshData> mesh_, stand_in_;  ///< stand_in_: none for a small mesh
  std::shared_ptr<const MeshData> shown_;            ///< the parts of mesh_ the last full frame showed
  // In the window's context, which outlives the viewport.
  std::unique_ptr<PortraitRenderer> portrait_, stand_in_portrait_;
  bool drew_stand_in_ = false;
  ScreenRect drawn_in_;  ///< where the last frame was drawn
};

}  // namespace airbrush::studio
