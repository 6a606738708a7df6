// The Shading, Lines and View panels (panels.h).
#include "panels.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/look/stroke_texture.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/palette.h"

namespace airbrush::studio {
namespace {

constexpr auto kParams = kParameterizationNames.c_names();
constexpr auto kSources = kShadingSourceNames.c_names();
constexpr auto kMethods = kLineMethodNames.c_names();

// The image source's disk editor: the painting with the sphere's disk over it; drag inside to move the disk,
// drag with Shift to size it.
void circle_editor(Look& look, ShadingPanelState& ui, const Painting& painting) {
  const Image& art = painting.art;
  if (!look.image_circle && ui.found_circle_for != painting.path) {
    try {
      ui.found_circle = find_disk(art, painting.path);
    } catch (const Error&) {
      ui.found_circle = Circle{art.width * 0.5f, art.height * 0.5f, std::min(art.width, art.height) * 0.45f};
    }
    ui.found_circle_for = painting.path;
  }
  const Circle c = look.image_circle.value_or(ui.found_circle);
  const float scale = 300.0f / static_cast<float>(std::max(art.width, art.height));
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImGui::Image(painting.texture.imgui_id(), ImVec2(art.width * scale, art.height * scale));
  ImGui::GetWindowDrawList()->AddCircle(ImVec2(o.x + c.cx * scale, o.y + c.cy * scale), c.r * scale,
                                        IM_COL32(255, 60, 30, 255), 64, 2.0f);
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    const ImGuiIO& io = ImGui::GetIO();
    Circle moved = c;
    if (io.KeyShift) {
      moved.r = std::max(
          4.0f, std::hypot((io.MousePos.x - o.x) / scale - c.cx, (io.MousePos.y - o.y) / scale - c.cy));
    } else {
      moved.cx += io.MouseDelta.x / scale;
      moved.cy += io.MouseDelta.y / scale;
    }
    look.image_circle = moved;
  }
  ImGui::TextDisabled(look.image_circle ? "circle set by hand" : "circle found automatically");
  if (look.image_circle) {
    ImGui::DragFloat3("cx, cy, r", &look.image_circle->cx, 0.5f, 0.0f, 16384.0f);
    if (ImGui::SmallButton("find it again")) look.image_circle.reset();
  }
}

// The palette source's stops, its Monk presets and its highlight.
void palette_editor(PaletteParams& palette, ShadingPanelState& ui) {
  ImGui::SetNextItemWidth(150);
  ImGui::SliderInt("Monk preset", &ui.monk_preset, 1, 10);
  ImGui::SameLine();
  if (ImGui::SmallButton("apply"))
    palette = preset_palette("monk-" + std::to_string(ui.monk_preset), "preset");
  auto& stops = palette.stops;
  for (std::size_t i = 0; i < stops.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    edit_color("##c", stops[i].color);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(150);
    const float lo = i > 0 ? stops[i - 1].t : 0.0f, hi = i + 1 < stops.size() ? stops[i + 1].t : 1.0f;
    ImGui::SliderFloat("t", &stops[i].t, lo, hi);
    ImGui::SameLine();
    if (stops.size() > 2 && ImGui::SmallButton("x")) {
      stops.erase(stops.begin() + static_cast<long>(i));
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
  if (ImGui::Button("add stop")) {
    const ColorStop last = stops.back();
    stops.back().t = std::max(stops[stops.size() - 2].t, last.t - 0.1f);
    stops.push_back(last);
  }
  bool highlight = palette.highlight.has_value();
  if (ImGui::Checkbox("highlight", &highlight))
    palette.highlight = highlight ? std::optional<Highlight>(Highlight{}) : std::nullopt;
  if (palette.highlight) {
    edit_color("highlight color", palette.highlight->color);
    ImGui::SliderFloat("shininess", &palette.highlight->shininess, 1.0f, 200.0f);
    ImGui::SliderFloat("strength", &palette.highlight->strength, 0.0f, 1.0f);
  }
}

// The post-processing over any source: the rim, the blur on the sphere, the turn and the recolor.
void post_editor(PostParams& post) {
  bool rim = post.rim.has_value();
  if (ImGui::Checkbox("rim", &rim)) post.rim = rim ? std::optional<RimParams>(RimParams{}) : std::nullopt;
  if (post.rim) {
    ImGui::SliderFloat("rim width", &post.rim->width_degrees, 0.0f, 90.0f, "%.0f deg");
    ImGui::SliderFloat("rim softness", &post.rim->softness, 0.0f, 1.0f);
    ImGui::SliderFloat("rim strength", &post.rim->strength, 0.0f, 1.0f);
    edit_color("rim warm", post.rim->warm);
    ImGui::SameLine();
    edit_color("rim cool", post.rim->cool);
  }
  ImGui::SliderFloat("blur on sphere", &post.blur_degrees, 0.0f, 20.0f, "%.1f deg");
  ImGui::SliderFloat("rotate", &post.rotate_degrees, -180.0f, 180.0f, "%.0f deg");
  bool recolor = post.recolor.has_value();
  if (ImGui::Checkbox("recolor", &recolor))
    post.recolor = recolor ? std::optional<glm::vec3>(parse_hex_color(monk_swatches()[5], "")) : std::nullopt;
  if (post.recolor) {
    ImGui::SameLine();
    edit_color("tone", *post.recolor);
  }
}

// The surface's color: none (the map as it is), a color of its own (or a Monk swatch), or the mesh's.
void color_editor(SurfaceColor& color, ShadingPanelState& ui) {
  static constexpr const char* kChoices[] = {"none", "color", "vertex colors", "texture"};
  using Source = SurfaceColor::Source;
  int choice = color.source == Source::vertex    ? 2
               : color.source == Source::texture ? 3
               : color.source == Source::none    ? 0
                                                 : 1;
  if (ImGui::Combo("color", &choice, kChoices, 4)) {
    const Source chosen[] = {Source::none, Source::constant, Source::vertex, Source::texture};
    color.source = chosen[choice];
    if (color.source == Source::constant)
      color.color = parse_hex_color(monk_swatches()[std::clamp(ui.monk_preset, 1, 10) - 1], "");
  }
  if (color.source == Source::gradient) ImGui::TextDisabled("a gradient (set in the look file)");
  if (color.source != Source::constant) return;
  ImGui::SameLine();
  edit_color("##tint", color.color);
  ImGui::SliderInt("Monk swatch", &ui.monk_preset, 1, 10, "monk-%d");  // shared with the palette's preset
  ImGui::SameLine();
  if (ImGui::SmallButton("use"))
    color.color = parse_hex_color(monk_swatches()[std::clamp(ui.monk_preset, 1, 10) - 1], "");
}

// The depth cue: how strong, by depth or by distance from a focus, and where it starts and is full.
void depth_cue_editor(DepthCue& cue) {
  ImGui::SliderFloat("depth cue", &cue.strength, 0.0f, 1.0f, cue.strength > 0.0f ? "%.2f" : "off");
  if (!cue.enabled()) return;
  bool focus = cue.by == DepthCue::By::focus;
  if (ImGui::Checkbox("by distance from focus", &focus))
    cue.by = focus ? DepthCue::By::focus : DepthCue::By::depth;
  ImGui::DragFloatRange2("near, far", &cue.near, &cue.far, 0.005f, 0.0f, 1.0f, "near %.2f", "far %.2f",
                         ImGuiSliderFlags_AlwaysClamp);
  if (focus) ImGui::SliderFloat("focus", &cue.focus, 0.0f, 1.0f);
}

// The strokes' own settings, folded: contours, crease hysteresis, taper, length and widths.
void stroke_editor(StrokeLook& st, float crease_degrees) {
  if (!ImGui::TreeNode("strokes")) return;
  ImGui::Checkbox("smooth contours", &st.smooth_contours);
  ImGui::Checkbox("one-sided contours", &st.one_sided_contours);
  ImGui::SliderFloat("crease low", &st.crease_low_degrees, 0.0f, crease_degrees, "%.0f deg");
  ImGui::SliderFloat("taper", &st.taper_pixels, 0.0f, 64.0f, "%.0f px");
  ImGui::SliderFloat("min length", &st.min_length_pixels, 0.0f, 32.0f, "%.0f px");
  ImGui::SliderFloat("min loop", &st.min_loop_pixels, 0.0f, 64.0f, "%.0f px");
  ImGui::SliderFloat("warm blend", &st.warm_blend, 0.0f, 1.0f);
  ImGui::SliderFloat("width by depth", &st.width_by_depth, 0.0f, 2.0f);
  ImGui::SliderFloat("width by curvature", &st.width_by_curvature, 0.0f, 4.0f);
  ImGui::TreePop();
}

// "Shading", or "Shading: NAME" for a part, as one window whatever it edits.
std::string panel_title(const char* panel, const std::string& editing) {
  return std::string(panel) + (editing.empty() ? "" : ": " + editing) + "###" + panel;
}

}  // namespace

bool edit_color(const char* label, glm::vec3& linear) {
  glm::vec3 s = linear_to_srgb(glm::clamp(linear, 0.0f, 1.0f));
  if (!ImGui::ColorEdit3(label, &s.x, ImGuiColorEditFlags_NoInputs)) return false;
  linear = srgb_to_linear(s);
  return true;
}

void begin_panel(const std::string& title, const ScreenRect& where) {
  ImGui::SetNextWindowPos(ImVec2(where.x, where.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(where.width, where.height), ImGuiCond_Always);
  ImGui::Begin(title.c_str(), nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
}

void shading_panel(StudioDocument& doc, ShadingPanelState& ui, const Painting& painting,
                   const PreviewTexture& map, const PreviewTexture* specular, const ScreenRect& where,
                   const std::string& editing) {
  begin_panel(panel_title("Shading", editing), where);
  Look& look = doc.look;
  int source = static_cast<int>(look.source);
  if (ImGui::Combo("source", &source, kSources.data(), int(kSources.size())))
    look.source = static_cast<ShadingSource>(source);
  int param = static_cast<int>(look.parameterization);
  if (ImGui::Combo("parameterization", &param, kParams.data(), int(kParams.size())))
    look.parameterization = static_cast<Parameterization>(param);
  if (look.source == ShadingSource::palette) {
    palette_editor(look.palette, ui);
  } else if (look.source == ShadingSource::image) {
    ImGui::TextWrapped("lit sphere: %s",
                       look.image_path.empty() ? "(File > Open painting)" : look.image_path.c_str());
    if (!painting.empty() && painting.path == look.image_path) circle_editor(look, ui, painting);
  } else {
    ImGui::TextWrapped("capture: %zu triangles on %s", doc.regions.size(),
                       doc.art_path.empty() ? "(no painting)" : doc.art_path.c_str());
  }
  ImGui::Separator();
  post_editor(look.post);
  color_editor(look.color, ui);
  if (editing.empty()) depth_cue_editor(look.depth_cue);  // the whole picture's, not a part's
  const float side = specular && specular->id() ? 110.0f : 150.0f;
  if (map.id()) ImGui::Image(map.imgui_id(), ImVec2(side, side));
  if (specular && specular->id()) {
    ImGui::SameLine();
    ImGui::Image(specular->imgui_id(), ImVec2(side, side));
    ImGui::TextDisabled("diffuse x color + specular");
  }
  ImGui::End();
}

void lines_panel(DrawStyle& style, LineMethod& line_method, const ScreenRect& where,
                 const std::string& editing) {
  // Down to the status bar at most, scrolling what does not fit (layout.h).
  begin_panel(panel_title("Lines", editing), where);
  int method = static_cast<int>(line_method);
  if (ImGui::Combo("method", &method, kMethods.data(), int(kMethods.size())))
    line_method = static_cast<LineMethod>(method);
  ImGui::SliderFloat("crease", &style.crease_degrees, 0.0f, 180.0f, "%.0f deg");
  StrokeLook& st = style.strokes;
  stroke_editor(st, style.crease_degrees);
  st.crease_low_degrees = std::min(st.crease_low_degrees, style.crease_degrees);
  // Every kind's style: the feature-line kinds, then the strokes' own (suggestive contours, curvature lines).
  auto edit_style = [&](int id, const char* name, LineStyle& line) {
    ImGui::PushID(id);
    ImGui::Checkbox("##on", &line.enabled);
    ImGui::SameLine();
    edit_color("##color", line.color);
    ImGui::SameLine();
    if (ImGui::TreeNode(name)) {
      ImGui::SliderFloat("width", &line.width, 0.0f, 16.0f, "%.1f px");
      ImGui::SliderFloat("opacity", &line.opacity, 0.0f, 1.0f);
      ImGui::SliderFloat("softness", &line.softness, 0.0f, 1.0f);
      ImGui::TreePop();
    }
    ImGui::PopID();
  };
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    edit_style(static_cast<int>(k), std::string(line_kind_name(static_cast<LineKind>(k))).c_str(),
               style.lines[k]);
  edit_style(100, "suggestive", st.suggestive);
  edit_style(101, "curvature_ridge", st.curvature_ridge);
  edit_style(102, "curvature_valley", st.curvature_valley);
  if (st.suggestive.enabled)
    ImGui::SliderFloat("suggestive threshold", &st.suggestive_threshold, 0.0f, 200.0f, "%.1f",
                       ImGuiSliderFlags_Logarithmic);
  if (st.curvature_ridge.enabled || st.curvature_valley.enabled) {
    ImGui::SliderFloat("curvature threshold", &st.curvature_threshold, 0.5f, 100.0f, "%.1f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("curvature low", &st.curvature_low_threshold, 0.0f, st.curvature_threshold, "%.1f");
  }
  ImGui::SliderFloat("hidden lines", &st.hidden_opacity, 0.0f, 1.0f,
                     st.hidden_opacity > 0.0f ? "%.2f" : "off");
  if (st.hidden_opacity > 0.0f)
    ImGui::SliderFloat("hidden dashes", &st.hidden_dash_pixels, 0.0f, 40.0f,
                       st.hidden_dash_pixels > 0.0f ? "%.0f px" : "solid");
  // The strokes' texture: none, a built-in pattern, or the image the look names (kept as it is).
  {
    const std::vector<std::string>& patterns = builtin_stroke_textures();
    const bool image = !st.texture.empty() && !is_builtin_stroke_texture(st.texture);
    const std::string shown = st.texture.empty() ? "none" : image ? "image" : st.texture;
    if (ImGui::BeginCombo("stroke texture", shown.c_str())) {
      if (ImGui::Selectable("none", st.texture.empty())) st.texture.clear();
      for (const std::string& name : patterns)
        if (ImGui::Selectable(name.c_str(), st.texture == name)) st.texture = name;
      ImGui::EndCombo();
    }
    if (!st.texture.empty())
      ImGui::SliderFloat("texture period", &st.texture_period_pixels, 2.0f, 100.0f, "%.0f px",
                         ImGuiSliderFlags_Logarithmic);
  }
  // The picture's blur is the whole look's, not a part's.
  if (editing.empty()) ImGui::SliderFloat("image blur", &style.blur_pixels, 0.0f, 8.0f, "%.1f px");
  ImGui::End();
}

void view_panel(Look& look, ViewState& view, const glm::vec3& viewport_background, const ScreenRect& where) {
  begin_panel("View", where);
  ImGui::Checkbox("orthographic", &view.orthographic);
  if (ImGui::Button("frame all (F)")) view.frame_all();
  bool transparent = !look.background.has_value();
  if (ImGui::Checkbox("transparent background", &transparent))
    look.background = transparent ? std::nullopt : std::optional<glm::vec3>(viewport_background);
  if (look.background) edit_color("background", *look.background);
  // The light gizmo: drag on the disk; its centre points at the viewer.
  ImGui::Text("light (drag)");
  const float radius = 70.0f;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 centre(origin.x + radius, origin.y + radius);
  ImGui::InvisibleButton("light", ImVec2(2 * radius, 2 * radius));
  if (ImGui::IsItemActive()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    glm::vec2 d((m.x - centre.x) / radius, -(m.y - centre.y) / radius);
    if (glm::length(d) > 0.98f) d *= 0.98f / glm::length(d);
    look.light = glm::vec3(d, std::sqrt(1.0f - glm::dot(d, d)));
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCircleFilled(centre, radius, IM_COL32(235, 220, 205, 255), 48);
  dl->AddCircle(centre, radius, IM_COL32(120, 90, 80, 255), 48);
  const glm::vec3 l = glm::normalize(look.light);
  dl->AddCircleFilled(ImVec2(centre.x + l.x * radius, centre.y - l.y * radius), 6.0f,
                      IM_COL32(255, 190, 60, 255));
  ImGui::End();
}

}  // namespace airbrush::studio
