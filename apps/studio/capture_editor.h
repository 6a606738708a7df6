// CaptureEditor: the paper's interface for a captured shading model: triangles picked on a painting,
// placed on the hemisphere. Docked under the viewport. Left, the painting: click three points to add a
// triangle; drag a corner to move it, or shift-drag to move the whole triangle. Right, the hemisphere as an
// orthographic disk over the current map: the same on the spherical triangles. A new triangle is placed by
// its brightness under the key light (region_placement.h). The map is rebuilt while you drag.
#pragma once

#include <array>

#include <glm/vec2.hpp>

#include "document.h"
#include "layout.h"
#include "painting.h"
#include "preview_texture.h"

namespace airbrush::studio {

class CaptureEditor {
 public:
  /// Draws the editor at the layout's capture rectangle, editing doc.regions; the user's open height goes
  /// to `remembered`.
  void draw(StudioDocument& doc, const Painting& painting, const PreviewTexture& map,
            const ScreenLayout& layout, StudioLayout& remembered);
  /// The editor's height last frame (its title bar when folded; before the first frame, as folded).
  float height() const;
  /// A corner or triangle is being dragged.
  bool dragging() const { return drag_region_ >= 0; }
  /// Adds a capture triangle with these corners on `painting` (pixels) to `doc`, placed at a fresh spot on
  /// the disk by its brightness, and selects it; the look's source becomes the capture.
  void add_region(StudioDocument& doc, const Painting& painting, const std::array<glm::vec2, 3>& source);

 private:
  /// Where the painting and the disk are drawn this frame, and the mappings to and from them.
  struct Frame;
  void draw_toolbar(StudioDocument& doc);
  void draw_outlines(const StudioDocument& doc, const Frame& f) const;
  void handle_mouse(StudioDocument& doc, const Painting& painting, const Frame& f);

  float height_ = 0.0f;           ///< none yet
  std::string opened_for_ = "-";  ///< the painting the editor was last folded or unfolded for
  int selected_region_ = -1;
  int pending_points_ = 0;  ///< >0 while clicking the three corners of a new triangle
  std::array<glm::vec2, 3> pending_{};
  int drag_region_ = -1, drag_vertex_ = -1;
  bool drag_on_disk_ = false, drag_whole_ = false;
  glm::vec2 drag_last_{0.0f};
};

}  // namespace airbrush::studio
