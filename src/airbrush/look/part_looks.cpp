#include "airbrush/look/part_looks.h"

#include <algorithm>

#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/look/look_strokes.h"

namespace airbrush {

bool PartLooks::uniform() const {
  return looks.size() == 1 && std::all_of(visible.begin(), visible.end(), [](bool v) { return v; });
}

PartLooks part_looks(const Look& look, const std::vector<MeshPart>& parts) {
  PartLooks out;
  Look base = look;
  base.parts.clear();
  out.looks.push_back(base);
  std::vector<std::uint32_t> look_of_rule(look.parts.size(), 0);
  for (std::size_t r = 0; r < look.parts.size(); ++r) {
    const Look ruled = apply_rule(base, look.parts[r], look_name(look), "parts[" + std::to_string(r) + "]");
    std::size_t d = 0;
    while (d < out.looks.size() && !(out.looks[d] == ruled)) ++d;
    if (d == out.looks.size()) out.looks.push_back(ruled);
    look_of_rule[r] = static_cast<std::uint32_t>(d);
  }
  out.visible.assign(parts.size(), true);
  out.look_of.assign(parts.size(), 0);
  std::vector<bool> used(look.parts.size(), false);
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t r = 0; r < look.parts.size(); ++r) {
      if (!part_matches(parts[p], look.parts[r].match)) continue;
      used[r] = true;
      out.visible[p] = look.parts[r].visible;
      out.look_of[p] = look_of_rule[r];
      break;
    }
  // A rule that a part matches but an earlier rule takes is still in use for the warning's purpose.
  for (std::size_t r = 0; r < look.parts.size(); ++r)
    if (!used[r] && std::none_of(parts.begin(), parts.end(),
                                 [&](const MeshPart& p) { return part_matches(p, look.parts[r].match); }))
      out.unmatched.push_back(r);
  // Looks no shown part uses stay (their indices are the rules'), but drawing skips them.
  return out;
}

ShownFigure shown_figure(const std::shared_ptr<const MeshData>& figure, const Look& look) {
  const PartLooks parts = part_looks(look, figure->topology().parts);
  ShownFigure out;
  out.mesh = figure->with_parts(parts.visible);
  out.looks = parts.looks;
  out.unmatched = parts.unmatched;
  for (std::uint32_t p = 0; p < parts.visible.size(); ++p)
    if (parts.visible[p]) out.look_of.push_back(parts.look_of[p]), out.part_in_figure.push_back(p);
  return out;
}

std::vector<StrokeSettings> ShownFigure::stroke_settings(std::vector<std::uint32_t>& settings_of_part) const {
  std::vector<StrokeSettings> all;
  for (const Look& l : looks) all.push_back(airbrush::stroke_settings(l));
  std::vector<StrokeSettings> distinct;
  const std::vector<std::uint32_t> of_look = distinct_indices(
      all, [](const StrokeSettings& s) { return s; }, distinct);
  settings_of_part.resize(look_of.size());
  for (std::size_t p = 0; p < look_of.size(); ++p) settings_of_part[p] = of_look[look_of[p]];
  return distinct;
}

}  // namespace airbrush
