// line_segments: feature lines made ready to draw. Each kind's edges are joined into chains by chain_edges
// (as the strokes' are: through the vertices that exactly two edges of the kind share, and at a junction
// along the straightest branch), and every run of edges that looks straight from the camera becomes one
// segment. On a dense mesh, where edges are a pixel or two long on screen, that is a
// third as many segments to draw, and no overlapping ends along a straight stretch.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/lines/chains.h"
#include "airbrush/lines/feature_lines.h"

namespace airbrush {

struct SegmentParams {
  glm::mat4 view{1.0f};        ///< mesh to eye space
  glm::mat4 projection{1.0f};  ///< eye to clip space
  glm::vec2 viewport{1.0f};    ///< pixels
  /// A dropped vertex lies within this many pixels of its segment on screen ...
  float tolerance_pixels = 0.3f;
  /// ... and within this distance of it in eye-space depth (mesh units).
  float depth_tolerance = 1e-3f;
};

struct LineSegments {
  /// endpoints[kind]: clip-space endpoints, two per segment, chain by chain.
  std::array<std::vector<glm::vec4>, kLineKindCount> endpoints;
  std::size_t segment_count() const;
};

/// Scratch buffers reused across calls, one set per kind.
struct SegmentScratch {
  struct Kind {
    std::vector<EdgeChain> chains;     ///< the kind's chains
    std::vector<std::uint32_t> chain;  ///< the vertices of the chain being simplified (a loop closed)
    std::vector<glm::vec4> clip;       ///< their clip positions
    std::vector<glm::vec3> screen;     ///< their pixel positions (x, y) and eye depth
  };
  std::array<Kind, kLineKindCount> kinds;
};

/// Joins and simplifies `lines` (whose vertex indices index `positions`) for the camera of `params`. Every
/// edge is covered: a segment replaces a run of edges only where each vertex it drops lies within the
/// tolerances, and never across a vertex behind the eye. Kinds in parallel; deterministic.
void build_segments(const FeatureLines& lines, const std::vector<glm::vec3>& positions,
                    const SegmentParams& params, LineSegments& out, SegmentScratch& scratch);

}  // namespace airbrush
