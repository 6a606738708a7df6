#include "dialogs.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace airbrush::studio {
namespace {

namespace fs = std::filesystem;

}  // namespace

void Dialogs::show_error(const std::string& message) {
  error_ = message;
  open_error_ = true;
  std::cerr << "airbrush-studio: " << message << "\n";
}

void Dialogs::ask_path(const std::string& title, const std::string& start,
                       std::function<void(const std::string&)> action) {
  path_title_ = title;
  path_ = start.empty() ? fs::current_path().string() + "/" : start;
  path_action_ = std::move(action);
}

void Dialogs::draw(const DialogActions& actions) {
  if (open_error_) ImGui::OpenPopup("Error"), open_error_ = false;
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(error_.c_str());
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (open_recovery_) ImGui::OpenPopup("Recover"), open_recovery_ = false;
  if (ImGui::BeginPopupModal("Recover", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The studio did not close cleanly last time. Restore that session?");
    if (ImGui::Button("Restore")) {
      if (recovered_ && actions.restore) actions.restore(*recovered_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  draw_quit_prompt(actions);
  draw_file_dialog();
}

void Dialogs::draw_quit_prompt(const DialogActions& actions) {
  if (confirming_quit_) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("The look has unsaved changes.");
  auto answer = [&](const std::function<void()>& action) {
    confirming_quit_ = false;
    ImGui::CloseCurrentPopup();
    if (action) action();
  };
  if (ImGui::Button("Save and quit")) answer(actions.save_and_quit);
  ImGui::SameLine();
  if (ImGui::Button("Quit without saving")) answer(actions.quit);
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) answer(actions.cancel_quit);
  ImGui::EndPopup();
}

void Dialogs::draw_file_dialog() {
  if (path_title_.empty()) return;
  ImGui::OpenPopup(path_title_.c_str());
  ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(path_title_.c_str())) return;
  ImGui::SetNextItemWidth(-1);
  const bool enter = ImGui::InputText("##path", &path_, ImGuiInputTextFlags_EnterReturnsTrue);
  std::error_code ec;
  const fs::path folder = fs::is_directory(path_, ec) ? fs::path(path_) : fs::path(path_).parent_path();
  ImGui::BeginChild("listing", ImVec2(0, -30), true);
  if (ImGui::Selectable("..")) path_ = folder.parent_path().string() + "/";
  std::vector<fs::directory_entry> entries;
  for (const auto& e : fs::directory_iterator(folder, ec)) entries.push_back(e);
  std::sort(entries.begin(), entries.end());
  for (const auto& e : entries) {
    const bool is_folder = e.is_directory(ec);
    const std::string name = e.path().filename().string() + (is_folder ? "/" : "");
    if (name[0] != '.' && ImGui::Selectable(name.c_str())) path_ = e.path().string() + (is_folder ? "/" : "");
  }
  ImGui::EndChild();
  const bool ok = ImGui::Button("OK") || enter;
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel");
  if (ok || cancel) {
    const auto action = std::move(path_action_);
    const std::string path = path_;
    path_title_.clear();
    ImGui::CloseCurrentPopup();
    if (ok && action) action(path);
  }
  ImGui::EndPopup();
}

}  // namespace airbrush::studio
