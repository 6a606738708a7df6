// The studio's menu bar, status bar, shortcuts and the answers of its dialogs.
// GLFW for its key codes alone (Dear ImGui 1.86 names keys by them); no GL here.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <filesystem>

#include "studio_app.h"

namespace airbrush::studio {

void StudioApp::draw_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    auto ask = [&](const char* item, const char* title, void (StudioApp::*action)(const std::string&),
                   const std::string& start = "") {
      if (ImGui::MenuItem(item))
        dialogs_.ask_path(title, start, [this, action](const std::string& p) { (this->*action)(p); });
    };
    ask("Open mesh...", "Open mesh", &StudioApp::open_mesh);
    ask("Open painting...", "Open painting", &StudioApp::open_painting);
    ask("Open look...", "Open look", &StudioApp::open_look);
    if (ImGui::BeginMenu("Open recent", !session_.recent().empty())) {
      for (const std::string& p :
           std::vector<std::string>(session_.recent().begin(), session_.recent().end()))
        if (ImGui::MenuItem(p.c_str())) open_any(p);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save look", "Ctrl+S", false, !session_.look_path().empty()))
      save_look_to(session_.look_path());
    ask("Save look as...", "Save look as", &StudioApp::save_look_to, session_.look_path());
    ask("Save map...", "Save map (.png or .exr)", &StudioApp::save_map_to);
    if (ImGui::MenuItem("Export render..."))
      dialogs_.ask_path("Export render (.png, .exr; .svg or .pdf: the lines as vectors)", "",
                        [this](const std::string& p) {
                          export_render(p, dialogs_.export_size[0], dialogs_.export_size[1]);
                        });
    ImGui::InputInt2("export size", dialogs_.export_size);
    if (ImGui::MenuItem("Record turntable...", nullptr, false, !recording()))
      dialogs_.ask_path("Record the view's turntable (.mp4, .webm, .gif; .png: numbered frames)", "",
                        [this](const std::string& p) {
                          record_turntable(p, dialogs_.turntable_frames, dialogs_.export_size[0],
                                           dialogs_.export_size[1]);
                        });
    ImGui::InputInt("turntable frames", &dialogs_.turntable_frames);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) request_quit();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, session_.can_undo())) undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, session_.can_redo())) redo();
    ImGui::EndMenu();
  }
  const std::string& path = session_.look_path();
  ImGui::TextDisabled("%s%s", path.empty() ? "untitled look" : path.c_str(), session_.unsaved() ? " *" : "");
  ImGui::EndMainMenuBar();
}

void StudioApp::draw_status_bar(const ScreenLayout& layout) {
  const ScreenRect& at = layout.status;
  ImGui::SetNextWindowPos(ImVec2(at.x, at.y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(at.width, at.height), ImGuiCond_Always);
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  const FrameStats& s = viewport_.stats();
  const std::size_t faces = viewport_.mesh()->topology().face_count();
  const char* mesh = session_.doc().mesh.c_str();
  const MeshPart* part = selected_part();
  const std::string editing = part ? " | editing part " + part->name : "";
  if (!viewport_error_.empty())
    ImGui::TextColored(ImVec4(0.7f, 0.1f, 0.1f, 1), "cannot draw: %s", viewport_error_.c_str());
  else if (recording())
    ImGui::Text("recording %s: frame %d of %d", recording_->path().c_str(), recording_->done() + 1,
                recording_->frames());
  else if (const MeshData* stand_in = viewport_.stand_in_drawn())
    ImGui::Text("%.1f ms | preview while dragging: %zu of %zu triangles | %s", last_frame_ms_,
                stand_in->topology().face_count(), faces, mesh);
  else if (viewport_.view.line_method == LineMethod::strokes)
    ImGui::Text(
        "%.1f ms | %zu triangles | strokes: %zu (contour %zu, ridge %zu, valley %zu, boundary %zu) | %s%s",
        last_frame_ms_, faces, s.strokes_drawn, s.strokes_per_kind[0], s.strokes_per_kind[4],
        s.strokes_per_kind[5], s.strokes_per_kind[2], mesh, editing.c_str());
  else
    ImGui::Text(
        "%.1f ms | %zu triangles | lines: %zu (silhouette %zu/%zu, ridge %zu, valley %zu, boundary %zu) | "
        "%s%s",
        last_frame_ms_, faces, s.lines_drawn, s.per_kind[0], s.per_kind[1], s.per_kind[4], s.per_kind[5],
        s.per_kind[2], mesh, editing.c_str());
  ImGui::End();
}

void StudioApp::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) io.KeyShift ? redo() : undo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) redo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false) && !session_.look_path().empty())
    save_look_to(session_.look_path());
  if (io.WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) viewport_.view.frame_all();
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) parts_panel_.selected.reset();
}

DialogActions StudioApp::dialog_actions() {
  DialogActions a;
  a.restore = [this](const StudioDocument& doc) { apply_document(doc); };
  a.save_and_quit = [this] {
    quit_requested_ = false;
    auto save_and_close = [this](const std::string& path) {
      save_look_to(path);
      if (!session_.unsaved()) window_.close();
    };
    if (session_.look_path().empty())
      dialogs_.ask_path("Save look as", std::filesystem::current_path().string() + "/look.json",
                        save_and_close);
    else
      save_and_close(session_.look_path());
  };
  a.quit = [this] { window_.close(); };
  a.cancel_quit = [this] { quit_requested_ = false; };
  return a;
}

}  // namespace airbrush::studio
