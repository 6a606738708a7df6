// EdgeSelection: the few edges that parallel tasks pick out of many, gathered into FeatureLines in a fixed
// order. Each task writes its picks (edge id and kind) into its own slice through a bare pointer, so nothing
// is written for the edges not picked; then a scan per kind places every task's picks, in task order. The
// result never depends on the thread count. Used by brute force and by the hierarchy.
#pragma once

#include <cstdint>
#include <vector>

#include "airbrush/core/parallel.h"
#include "airbrush/lines/feature_lines.h"

namespace airbrush {

class EdgeSelection {
 public:
  /// A picked edge packed as its id in the low 29 bits and its kind in the top 3.
  static constexpr std::uint32_t kKindShift = 29;
  static constexpr std::uint32_t kEdgeMask = (1u << kKindShift) - 1;
  static std::uint32_t pack(std::size_t edge, LineKind kind) {
    return static_cast<std::uint32_t>(edge) | (static_cast<std::uint32_t>(kind) << kKindShift);
  }

  /// Runs `pick(task, out)` for every task, in parallel unless `serial`. Task t may write at most
  /// capacity[t + 1] - capacity[t] packed edges through `out` (a std::uint32_t*&, advanced as it writes).
  template <class Pick>
  void run(const std::vector<std::size_t>& capacity, bool serial, Pick&& pick) {
    const std::size_t tasks = capacity.empty() ? 0 : capacity.size() - 1;
    picked_.resize(capacity.empty() ? 0 : capacity.back());
    begin_.assign(capacity.begin(), capacity.end());
    count_.resize(tasks);
    std::uint32_t* const all = picked_.data();
    std::uint32_t* const counts = count_.data();
    const std::size_t* const begin = begin_.data();
    auto one = [=, &pick](std::size_t t) {
      std::uint32_t* const first = all + begin[t];
      std::uint32_t* out = first;
      pick(t, out);
      counts[t] = static_cast<std::uint32_t>(out - first);
    };
    for_each_task(tasks, serial, one);
  }

  /// Replaces out[k], for every kind k in `kinds` (a bit mask of 1 << k), by the picks of that kind: their
  /// vertex pairs from `edge_vertices`, in task order and, within a task, in the order picked.
  void gather(const glm::uvec2* edge_vertices, unsigned kinds, bool serial, FeatureLines& out);

  /// Every kind's bit, for gather.
  static constexpr unsigned kAllKinds = (1u << kLineKindCount) - 1;

 private:
  std::vector<std::uint32_t> picked_;
  std::vector<std::size_t> begin_;
  std::vector<std::uint32_t> count_;
  std::vector<std::uint32_t> offsets_;  ///< per task and kind: where its picks go in out[kind]
};

}  // namespace airbrush
