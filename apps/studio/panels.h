// The studio's panels that are functions of what they edit: each draws its Dear ImGui window at its place
// in the layout, over the part of the document it edits and a small state of its own, and changes nothing
// else. (The capture editor, which keeps a selection and drags, is a class: capture_editor.h.)
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "airbrush/geometry/mesh.h"
#include "airbrush/look/look.h"
#include "airbrush/render/renderer.h"
#include "airbrush/shading/lit_sphere.h"
#include "document.h"
#include "layout.h"
#include "painting.h"
#include "preview_texture.h"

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

/// The Shading panel at `where`: the look's source and its settings (the palette's stops, the image
/// source's disk on the open painting, the capture's count), the rim and the post-processing, the color
/// (none, a color, a Monk swatch, the mesh's vertex colors or texture), the depth cue (the whole look's:
/// strength and its near and far as the two handles of one range) and `map`'s preview: its diffuse and
/// specular layers side by side where it has two (`specular`). `editing` names what it edits in its title
/// ("" for the whole look).
void shading_panel(StudioDocument& doc, ShadingPanelState& ui, const Painting& painting,
                   const PreviewTexture& map, const PreviewTexture* specular, const ScreenRect& where,
                   const std::string& editing);

/// The Lines panel at `where`: the line method the viewport draws with, and every line and stroke setting
/// of `style`.
void lines_panel(DrawStyle& style, LineMethod& method, const ScreenRect& where, const std::string& editing);

/// The View panel at `where`: the projection and framing of `view`, the look's background
/// (`viewport_background` when it stops being transparent) and its key light's gizmo.
void view_panel(Look& look, ViewState& view, const glm::vec3& viewport_background, const ScreenRect& where);

/// What the Parts panel keeps between frames: the selected part, whose look the Shading and Lines panels
/// edit, and the filter over the list.
struct PartsPanelState {
  std::optional<std::size_t> selected;  ///< an index into the figure's parts; none: the whole look
  std::string filter;                   ///< only parts whose name or material contains this
  bool scroll_to_selected = false;      ///< the selection came from the viewport: bring it into view
};

/// The Parts panel at `where`: the figure's parts, each with its visibility toggle and the rule it follows
/// ("look", or the rule's number and glob), and which is selected. Toggling edits `look`'s rules
/// (part_rule_edit.h).
void parts_panel(Look& look, const std::vector<MeshPart>& parts, PartsPanelState& ui,
                 const ScreenRect& where);

/// Begins a panel's window, fixed at `where`: with ImGui::End after.
void begin_panel(const std::string& title, const ScreenRect& where);

/// A color edit over a linear color, shown and picked in sRGB as painters expect.
bool edit_color(const char* label, glm::vec3& linear);

}  // namespace airbrush::studio
