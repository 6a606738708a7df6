#include "airbrush/lines/edge_selection.h"
#include "airbrush/core/parallel.h"

#include <array>

namespace airbrush {

void EdgeSelection::gather(const glm::uvec2* edge_vertices, unsigned kinds, bool serial, FeatureLines& out) {
  const std::size_t tasks = count_.size();
  offsets_.assign(tasks * kLineKindCount, 0);
  auto count_kinds = [&](std::size_t t) {
    const std::uint32_t* first = picked_.data() + begin_[t];
    std::uint32_t* counts = offsets_.data() + t * kLineKindCount;
    for (const std::uint32_t* p = first; p != first + count_[t]; ++p) ++counts[*p >> kKindShift];
  };
  for_each_task(tasks, serial, count_kinds);
  // An exclusive scan per kind, over the tasks in order.
  std::array<std::size_t, kLineKindCount> totals{};
  for (std::size_t t = 0; t < tasks; ++t)
    for (std::size_t k = 0; k < kLineKindCount; ++k) {
      std::uint32_t& c = offsets_[t * kLineKindCount + k];
      const std::uint32_t n = c;
      c = static_cast<std::uint32_t>(totals[k]);
      totals[k] += n;
    }
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    if (kinds & (1u << k)) out.edges[k].resize(totals[k]);
  auto scatter = [&](std::size_t t) {
    std::size_t cursor[kLineKindCount];
    for (std::size_t k = 0; k < kLineKindCount; ++k) cursor[k] = offsets_[t * kLineKindCount + k];
    const std::uint32_t* first = picked_.data() + begin_[t];
    for (const std::uint32_t* p = first; p != first + count_[t]; ++p) {
      const std::uint32_t k = *p >> kKindShift;
      if (!(kinds & (1u << k))) continue;
      out.edges[k][cursor[k]++] = edge_vertices[*p & kEdgeMask];
    }
  };
  for_each_task(tasks, serial, scatter);
}

}  // namespace airbrush
