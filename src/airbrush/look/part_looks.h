// part_looks: how a figure's parts are drawn under a look with part rules: which are shown, and with which
// of a few distinct looks (the look itself, and each rule's overrides over it). The renderer builds one map
// per distinct shading and finds strokes once per distinct line settings.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "airbrush/geometry/mesh.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/view_strokes.h"
#include "airbrush/look/look.h"

namespace airbrush {

struct PartLooks {
  std::vector<bool> visible;           ///< per part: shown (no rule hides it)
  std::vector<std::uint32_t> look_of;  ///< per part: the index of its look in `looks`
  std::vector<Look> looks;             ///< the distinct looks, looks[0] the look itself without rules
  std::vector<std::size_t>
      unmatched;  ///< the rules whose glob matches none of the parts (a warning, not an error)

  /// Whether every part is shown with the look itself (no rule changes anything here).
  bool uniform() const;
};

/// The looks of `parts` under `look`: for each part the first rule whose glob matches its name or material
/// (apply_rule), or the look itself. Looks that come out equal are one.
PartLooks part_looks(const Look& look, const std::vector<MeshPart>& parts);

/// A figure as a look shows it: the parts it shows (a MeshData of those alone) and each one's look.
struct ShownFigure {
  std::shared_ptr<const MeshData> mesh;       ///< the shown parts (the figure itself when all are shown)
  std::vector<Look> looks;                    ///< as PartLooks::looks
  std::vector<std::uint32_t> look_of;         ///< per shown part
  std::vector<std::uint32_t> part_in_figure;  ///< per shown part, its index among the figure's parts
  std::vector<std::size_t> unmatched;         ///< as PartLooks::unmatched

  /// The stroke settings each shown part is drawn with, distinct ones once: `settings_of_part` (one entry
  /// per shown part) indexes the result. For find_figure_strokes.
  std::vector<StrokeSettings> stroke_settings(std::vector<std::uint32_t>& settings_of_part) const;
};

/// `figure` under `look`'s part rules (part_looks).
ShownFigure shown_figure(const std::shared_ptr<const MeshData>& figure, const Look& look);

/// The distinct values `key` gives over `items`, and each item's index among them: for one map per
/// distinct shading (key: map_inputs) or one stroke pass per distinct draw style.
template <class T, class Key>
std::vector<std::uint32_t> distinct_indices(const std::vector<T>& items, Key key,
                                            std::vector<decltype(key(items[0]))>& distinct) {
  std::vector<std::uint32_t> index(items.size());
  distinct.clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto k = key(items[i]);
    std::size_t d = 0;
    while (d < distinct.size() && !(distinct[d] == k)) ++d;
    if (d == distinct.size()) distinct.push_back(std::move(k));
    index[i] = static_cast<std::uint32_t>(d);
  }
  return index;
}

}  // namespace airbrush
