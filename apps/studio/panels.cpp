// The studio's menus, panels, status bar and modal dialogs: one function a panel (see panels.h).
#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/palette.h"
#include "studio_app.h"

namespace airbrush::studio {
namespace {

namespace fs = std::filesystem;

constexpr float kStatusBarHeight = 26.0f;  // along the window's bottom
constexpr float kLinesPanelTop = 556.0f;   // under the Shading panel

// A color edit over a linear color, shown and picked in sRGB as painters expect.
bool edit_color(const char* label, glm::vec3& linear) {
  glm::vec3 s = linear_to_srgb(glm::clamp(linear, 0.0f, 1.0f));
  if (!ImGui::ColorEdit3(label, &s.x, ImGuiColorEditFlags_NoInputs)) return false;
  linear = srgb_to_linear(s);
  return true;
}

constexpr auto kParams = kParameterizationNames.c_names();
constexpr auto kSources = kShadingSourceNames.c_names();
constexpr auto kMethods = kLineMethodNames.c_names();

// The image source's disk editor: the painting with the sphere's disk over it; drag inside to move the disk,
// drag with Shift to size it.
void circle_editor(Look& look, ShadingPanelState& ui, const PaintingView& painting) {
  const Image& art = *painting.art;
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
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(painting.art_texture)),
               ImVec2(art.width * scale, art.height * scale));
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

}  // namespace

void StudioApp::draw_menu() {
  auto ask = [&](const char* title, std::function<void(const std::string&)> action,
                 const std::string& start) {
    dialog_title_ = title;
    dialog_path_ = start.empty() ? fs::current_path().string() + "/" : start;
    dialog_action_ = std::move(action);
  };
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open mesh..."))
      ask(
          "Open mesh", [this](const std::string& p) { open_mesh(p); }, "");
    if (ImGui::MenuItem("Open painting..."))
      ask(
          "Open painting", [this](const std::string& p) { open_painting(p); }, "");
    if (ImGui::MenuItem("Open look..."))
      ask(
          "Open look", [this](const std::string& p) { open_look(p); }, "");
    if (ImGui::BeginMenu("Open recent", !recent_.empty())) {
      for (const std::string& p : std::vector<std::string>(recent_.begin(), recent_.end()))
        if (ImGui::MenuItem(p.c_str())) open_any(p);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save look", "Ctrl+S", false, !look_path_.empty())) save_look_to(look_path_);
    if (ImGui::MenuItem("Save look as..."))
      ask(
          "Save look as", [this](const std::string& p) { save_look_to(p); }, look_path_);
    if (ImGui::MenuItem("Save map..."))
      ask(
          "Save map (.png or .exr)", [this](const std::string& p) { save_map_to(p); }, "");
    if (ImGui::MenuItem("Export render..."))
      ask(
          "Export render (.png, .exr; .svg or .pdf: the lines as vectors)",
          [this](const std::string& p) { export_render(p, export_size_[0], export_size_[1]); }, "");
    ImGui::InputInt2("export size", export_size_);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, history_.can_undo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, history_.can_redo())) redo();
    ImGui::EndMenu();
  }
  ImGui::TextDisabled("%s%s", look_path_.empty() ? "untitled look" : look_path_.c_str(),
                      doc_ == saved_ ? "" : " *");
  ImGui::EndMainMenuBar();
}

void shading_panel(StudioDocument& doc, ShadingPanelState& ui, const PaintingView& painting) {
  ImGui::SetNextWindowPos(ImVec2(8, 28), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(330, 520), ImGuiCond_Always);
  ImGui::Begin("Shading", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  Look& look = doc.look;
  int source = static_cast<int>(look.source);
  if (ImGui::Combo("source", &source, kSources.data(), int(kSources.size())))
    look.source = static_cast<ShadingSource>(source);
  int param = static_cast<int>(look.parameterization);
  if (ImGui::Combo("parameterization", &param, kParams.data(), int(kParams.size())))
    look.parameterization = static_cast<Parameterization>(param);
  if (look.source == ShadingSource::palette) {
    ImGui::SetNextItemWidth(150);
    ImGui::SliderInt("Monk preset", &ui.monk_preset, 1, 10);
    ImGui::SameLine();
    if (ImGui::SmallButton("apply")) {
      look.palette = preset_palette("monk-" + std::to_string(ui.monk_preset), "preset");
    }
    auto& stops = look.palette.stops;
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
    bool highlight = look.palette.highlight.has_value();
    if (ImGui::Checkbox("highlight", &highlight))
      look.palette.highlight = highlight ? std::optional<Highlight>(Highlight{}) : std::nullopt;
    if (look.palette.highlight) {
      edit_color("highlight color", look.palette.highlight->color);
      ImGui::SliderFloat("shininess", &look.palette.highlight->shininess, 1.0f, 200.0f);
      ImGui::SliderFloat("strength", &look.palette.highlight->strength, 0.0f, 1.0f);
    }
  } else if (look.source == ShadingSource::image) {
    ImGui::TextWrapped("lit sphere: %s",
                       look.image_path.empty() ? "(File > Open painting)" : look.image_path.c_str());
    if (painting.art && !painting.art->empty() && painting.path == look.image_path)
      circle_editor(look, ui, painting);
  } else {
    ImGui::TextWrapped("capture: %zu triangles on %s", doc.regions.size(),
                       doc.art_path.empty() ? "(no painting)" : doc.art_path.c_str());
  }
  ImGui::Separator();
  bool rim = look.post.rim.has_value();
  if (ImGui::Checkbox("rim", &rim))
    look.post.rim = rim ? std::optional<RimParams>(RimParams{}) : std::nullopt;
  if (look.post.rim) {
    ImGui::SliderFloat("rim width", &look.post.rim->width_degrees, 0.0f, 90.0f, "%.0f deg");
    ImGui::SliderFloat("rim softness", &look.post.rim->softness, 0.0f, 1.0f);
    ImGui::SliderFloat("rim strength", &look.post.rim->strength, 0.0f, 1.0f);
    edit_color("rim warm", look.post.rim->warm);
    ImGui::SameLine();
    edit_color("rim cool", look.post.rim->cool);
  }
  ImGui::SliderFloat("blur on sphere", &look.post.blur_degrees, 0.0f, 20.0f, "%.1f deg");
  ImGui::SliderFloat("rotate", &look.post.rotate_degrees, -180.0f, 180.0f, "%.0f deg");
  bool recolor = look.post.recolor.has_value();
  if (ImGui::Checkbox("recolor", &recolor))
    look.post.recolor =
        recolor ? std::optional<glm::vec3>(parse_hex_color(monk_swatches()[5], "")) : std::nullopt;
  if (look.post.recolor) {
    ImGui::SameLine();
    edit_color("tone", *look.post.recolor);
  }
  if (painting.map_texture)
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(painting.map_texture)),
                 ImVec2(150, 150));
  ImGui::End();
}

void lines_panel(DrawStyle& style, LineMethod& line_method) {
  ImGui::SetNextWindowPos(ImVec2(8, kLinesPanelTop), ImGuiCond_Always);
  // Down to the status bar at most, scrolling what does not fit: on a 900 px window the last rows (hidden
  // dashes, image blur) fell off the screen.
  const float room = ImGui::GetIO().DisplaySize.y - kLinesPanelTop - kStatusBarHeight - 4.0f;
  ImGui::SetNextWindowSize(ImVec2(330, std::clamp(room, 120.0f, 440.0f)), ImGuiCond_Always);
  ImGui::Begin("Lines", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  int method = static_cast<int>(line_method);
  if (ImGui::Combo("method", &method, kMethods.data(), int(kMethods.size())))
    line_method = static_cast<LineMethod>(method);
  ImGui::SliderFloat("crease", &style.crease_degrees, 0.0f, 180.0f, "%.0f deg");
  StrokeLook& st = style.strokes;
  if (ImGui::TreeNode("strokes")) {
    ImGui::Checkbox("smooth contours", &st.smooth_contours);
    ImGui::Checkbox("one-sided contours", &st.one_sided_contours);
    ImGui::SliderFloat("crease low", &st.crease_low_degrees, 0.0f, style.crease_degrees, "%.0f deg");
    ImGui::SliderFloat("taper", &st.taper_pixels, 0.0f, 64.0f, "%.0f px");
    ImGui::SliderFloat("min length", &st.min_length_pixels, 0.0f, 32.0f, "%.0f px");
    ImGui::SliderFloat("warm blend", &st.warm_blend, 0.0f, 1.0f);
    ImGui::SliderFloat("width by depth", &st.width_by_depth, 0.0f, 2.0f);
    ImGui::SliderFloat("width by curvature", &st.width_by_curvature, 0.0f, 4.0f);
    ImGui::TreePop();
  }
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
  ImGui::SliderFloat("image blur", &style.blur_pixels, 0.0f, 8.0f, "%.1f px");
  ImGui::End();
}

void view_panel(Look& look, ViewState& view, const glm::vec3& viewport_background, float window_width) {
  ImGui::SetNextWindowPos(ImVec2(window_width - 238, 28), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(230, 300), ImGuiCond_Always);
  ImGui::Begin("View", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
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

void StudioApp::draw_status_bar(double frame_ms) {
  int w = 1, h = 1;
  glfwGetFramebufferSize(window_, &w, &h);
  ImGui::SetNextWindowPos(ImVec2(0, static_cast<float>(h) - kStatusBarHeight), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(w), kStatusBarHeight), ImGuiCond_Always);
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const FrameStats& s = (drew_preview_ ? stand_in_portrait_ : portrait_)->stats();
  if (drew_preview_)
    ImGui::Text("%.1f ms | preview while dragging: %zu of %zu triangles | %s", frame_ms,
                stand_in_->topology().face_count(), mesh_->topology().face_count(), doc_.mesh.c_str());
  else if (view_.line_method == LineMethod::strokes)
    ImGui::Text(
        "%.1f ms | %zu triangles | strokes: %zu (contour %zu, ridge %zu, valley %zu, boundary %zu) | %s",
        frame_ms, mesh_->topology().face_count(), s.strokes_drawn, s.strokes_per_kind[0],
        s.strokes_per_kind[4], s.strokes_per_kind[5], s.strokes_per_kind[2], doc_.mesh.c_str());
  else
    ImGui::Text(
        "%.1f ms | %zu triangles | lines: %zu (silhouette %zu/%zu, ridge %zu, valley %zu, boundary %zu) | %s",
        frame_ms, mesh_->topology().face_count(), s.lines_drawn, s.per_kind[0], s.per_kind[1], s.per_kind[4],
        s.per_kind[5], s.per_kind[2], doc_.mesh.c_str());
  ImGui::End();
}

void StudioApp::draw_modals() {
  if (show_error_) {
    ImGui::OpenPopup("Error");
    show_error_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(error_.c_str());
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (offer_recovery_) {
    ImGui::OpenPopup("Recover");
    offer_recovery_ = false;
  }
  if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The studio did not close cleanly last time. Restore that session?");
    if (ImGui::Button("Restore")) {
      apply_document(*recovered_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (confirm_quit_) ImGui::OpenPopup("Unsaved changes");
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The look has unsaved changes.");
    if (ImGui::Button("Save and quit")) {
      if (look_path_.empty()) {
        dialog_title_ = "Save look as";
        dialog_path_ = fs::current_path().string() + "/look.json";
        dialog_action_ = [this](const std::string& p) {
          save_look_to(p);
          if (doc_ == saved_) glfwSetWindowShouldClose(window_, GLFW_TRUE);
        };
      } else {
        save_look_to(look_path_);
        if (doc_ == saved_) glfwSetWindowShouldClose(window_, GLFW_TRUE);
      }
      confirm_quit_ = quit_requested_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      confirm_quit_ = quit_requested_ = false;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  // The file dialog: a path to type or complete from the folder's listing.
  if (!dialog_title_.empty()) ImGui::OpenPopup(dialog_title_.c_str());
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  if (!dialog_title_.empty() && ImGui::BeginPopupModal(dialog_title_.c_str())) {
    ImGui::SetNextItemWidth(-1);
    const bool enter = ImGui::InputText("##path", &dialog_path_, ImGuiInputTextFlags_EnterReturnsTrue);
    std::error_code ec;
    const fs::path folder =
        fs::is_directory(dialog_path_, ec) ? fs::path(dialog_path_) : fs::path(dialog_path_).parent_path();
    ImGui::BeginChild("listing", ImVec2(0, -30), true);
    if (ImGui::Selectable("..")) dialog_path_ = folder.parent_path().string() + "/";
    std::vector<fs::directory_entry> entries;
    for (const auto& e : fs::directory_iterator(folder, ec)) entries.push_back(e);
    std::sort(entries.begin(), entries.end());
    for (const auto& e : entries) {
      const std::string name = e.path().filename().string() + (e.is_directory(ec) ? "/" : "");
      if (name[0] != '.' && ImGui::Selectable(name.c_str()))
        dialog_path_ = e.path().string() + (e.is_directory(ec) ? "/" : "");
    }
    ImGui::EndChild();
    if (ImGui::Button("OK") || enter) {
      const auto action = dialog_action_;
      const std::string path = dialog_path_;
      dialog_title_.clear();
      ImGui::CloseCurrentPopup();
      if (action) action(path);
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      dialog_title_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

}  // namespace airbrush::studio
