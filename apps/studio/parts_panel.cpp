// The Parts panel (panels.h): a figure's parts, their visibility and the rules they follow.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "airbrush/look/part_rule_edit.h"
#include "panels.h"

namespace airbrush::studio {
namespace {

// What part `p` follows, as the list shows it: "look" or "rule N: GLOB".
std::string rule_label(const Look& look, const MeshPart& p) {
  const std::optional<std::size_t> r = rule_of_part(look, p);
  if (!r) return "look";
  return "rule " + std::to_string(*r + 1) + ": " + look.parts[*r].match;
}

bool passes(const MeshPart& p, const std::string& filter) {
  return filter.empty() || p.name.find(filter) != std::string::npos ||
         p.material.find(filter) != std::string::npos;
}

// The listed parts' rows, only those in view drawn.
void draw_rows(Look& look, const std::vector<MeshPart>& parts, const std::vector<std::size_t>& listed,
               PartsPanelState& ui) {
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(listed.size()));
  const auto selected_row = std::find(listed.begin(), listed.end(), ui.selected.value_or(parts.size()));
  if (ui.scroll_to_selected && selected_row != listed.end())
    clipper.ForceDisplayRangeByIndices(static_cast<int>(selected_row - listed.begin()),
                                       static_cast<int>(selected_row - listed.begin()) + 1);
  while (clipper.Step()) {
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const std::size_t p = listed[row];
      const MeshPart& part = parts[p];
      ImGui::PushID(static_cast<int>(p));
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      bool shown = part_visible(look, part);
      if (ImGui::Checkbox("##shown", &shown)) set_part_look(look, part, look_of_part(look, part), shown);
      ImGui::TableNextColumn();
      if (ImGui::Selectable(part.name.c_str(), ui.selected == p)) ui.selected = p;
      if (ImGui::IsItemHovered() && !part.material.empty())
        ImGui::SetTooltip("material: %s", part.material.c_str());
      if (ui.scroll_to_selected && ui.selected == p) ImGui::SetScrollHereY(), ui.scroll_to_selected = false;
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", rule_label(look, part).c_str());
      ImGui::PopID();
    }
  }
}

}  // namespace

void parts_panel(Look& look, const std::vector<MeshPart>& parts, PartsPanelState& ui,
                 const ScreenRect& where) {
  begin_panel("Parts", where);
  if (ui.selected && *ui.selected >= parts.size()) ui.selected.reset();  // another mesh
  if (ImGui::Selectable("whole figure (the look itself)", !ui.selected)) ui.selected.reset();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##filter", "filter by name", &ui.filter);
  std::vector<std::size_t> listed;
  for (std::size_t p = 0; p < parts.size(); ++p)
    if (passes(parts[p], ui.filter) || ui.selected == p) listed.push_back(p);
  const ImGuiTableFlags flags =
      ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersOuter;
  if (ImGui::BeginTable("parts", 3, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("shown", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("part", ImGuiTableColumnFlags_WidthStretch, 0.6f);
    ImGui::TableSetupColumn("follows", ImGuiTableColumnFlags_WidthStretch, 0.4f);
    ImGui::TableHeadersRow();
    draw_rows(look, parts, listed, ui);
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace airbrush::studio
