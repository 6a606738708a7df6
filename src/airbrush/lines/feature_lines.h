// FeatureLines: the per-view edges to draw, as vertex index pairs, one list per kind.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "airbrush/core/enum_names.h"

namespace airbrush {

enum class LineKind : std::uint8_t { contour_warm, contour_cool, boundary, nonmanifold, ridge, valley };
/// One more than the last kind (a kind added after valley must move this; the names' table is sized by it).
inline constexpr std::size_t kLineKindCount = static_cast<std::size_t>(LineKind::valley) + 1;

/// The JSON and CLI names of the kinds.
inline constexpr EnumNames<LineKind, kLineKindCount> kLineKindNames{
    "line kind", {"contour_warm", "contour_cool", "boundary", "nonmanifold", "ridge", "valley"}};
/// The JSON and CLI name of a kind: "contour_warm", ..., "valley"; also the look's key for its style.
inline std::string_view line_kind_name(LineKind kind) {
  return kLineKindNames.name(kind);
}

struct FeatureLines {
  /// edges[kind]: (low, high) welded vertex indices of each edge of that kind, in increasing edge order.
  std::array<std::vector<glm::uvec2>, kLineKindCount> edges;

  std::vector<glm::uvec2>& operator[](LineKind k) { return edges[static_cast<std::size_t>(k)]; }
  const std::vector<glm::uvec2>& operator[](LineKind k) const { return edges[static_cast<std::size_t>(k)]; }
  std::size_t count(LineKind k) const { return (*this)[k].size(); }
  std::size_t total() const;
  bool operator==(const FeatureLines&) const = default;
};

}  // namespace airbrush
