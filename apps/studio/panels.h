// The studio's panels that are functions of what they edit: each draws its Dear ImGui window over the part of
// the document it edits and a small state of its own, and changes nothing else. (The capture editor, which
// edits the capture with the app's selection and drag state, is StudioApp's own.)
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>

#include "airbrush/image/image.h"
#include "airbrush/look/look.h"
#include "airbrush/render/renderer.h"
#include "airbrush/shading/lit_sphere.h"
#include "document.h"

namespace airbrush::studio {

/// How the viewport looks at the model: not part of the document (not undone, not saved).
struct ViewState {
  glm::quat rotation{1, 0, 0, 0};
  float zoom = 1.0f;
  glm::vec2 pan{0.0f};
  bool orthographic = false;
  LineMethod line_method = LineMethod::strokes;

  /// Frames the whole model again: no turn, zoom or pan (the projection and line method stay).
  void frame_all() { rotation = glm::quat(1, 0, 0, 0), zoom = 1.0f, pan = glm::vec2(0.0f); }
};

/// What the Shading panel keeps between frames that is not the document.
struct ShadingPanelState {
  int monk_preset = 5;           ///< the Monk skin-tone preset the "apply" button sets
  Circle found_circle;           ///< the disk found on ...
  std::string found_circle_for;  ///< ... this painting
};

/// The painting open in the studio and the textures that show it and the map, for the Shading panel.
struct PaintingView {
  const Image* art = nullptr;  ///< null or empty: none open
  std::string path;            ///< where it was opened from
  unsigned int art_texture = 0, map_texture = 0;
};

/// The Shading panel: the look's source and its settings (the palette's stops, the image source's disk on
/// the painting, the capture's count), the rim and the post-processing, and the map's preview.
void shading_panel(StudioDocument& doc, ShadingPanelState& ui, const PaintingView& painting);

/// The Lines panel: the line method the viewport draws with, and every line and stroke setting of `style`.
void lines_panel(DrawStyle& style, LineMethod& method);

/// The View panel, at the top right of a window `window_width` wide: the projection and framing of `view`,
/// the look's background (`viewport_background` when it stops being transparent) and its key light's gizmo.
void view_panel(Look& look, ViewState& view, const glm::vec3& viewport_background, float window_width);

}  // namespace airbrush::studio
