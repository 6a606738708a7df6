// The studio's panels that are functions of what they edit: each draws its Dear ImGui window over the part of
// the document it edits and a small view state, and changes nothing else. (The Shading panel and the capture
// editor, which show the painting's textures, are StudioApp's own.)
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/look/look.h"
#include "airbrush/render/renderer.h"

namespace airbrush::studio {

/// How the viewport looks at the model: not part of the document (not undone, not saved).
struct ViewState {
  glm::quat rotation{1, 0, 0, 0};
  float zoom = 1.0f;
  glm::vec2 pan{0.0f};
  bool orthographic = false;
  LineMethod line_method = LineMethod::strokes;
};

/// The Lines panel: the line method the viewport draws with, and every line and stroke setting of `style`.
void lines_panel(DrawStyle& style, LineMethod& method);

/// The View panel, at the top right of a window `window_width` wide: the projection and framing of `view`,
/// the look's background (`viewport_background` when it stops being transparent) and its key light's gizmo.
void view_panel(Look& look, ViewState& view, const glm::vec3& viewport_background, float window_width);

}  // namespace airbrush::studio
