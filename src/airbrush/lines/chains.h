// Chains: feature edges and contour segments joined into polylines, the skeleton of every stroke.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/geometry/face_adjacency.h"
#include "airbrush/lines/smooth_contours.h"

namespace airbrush {

/// A polyline over mesh vertices (or, for contours, over contour points); closed chains do not repeat their
/// first element at the end.
struct EdgeChain {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t>
      edges;  ///< indices into the chained edge list, edges[i] joins vertices i and i+1
  bool closed = false;
};

/// Joins `edges` (vertex pairs into `positions`) into chains. A chain passes through every vertex that
/// exactly two of the edges share. Where three or more meet, branches are paired straightest first (the
/// pair turning least, and by less than 90 degrees), a pair continuing one chain; the other branches end
/// there. Every edge lies in exactly one chain, once. Deterministic: the same edges give the same chains.
void chain_edges(std::span<const glm::uvec2> edges, const std::vector<glm::vec3>& positions,
                 std::vector<EdgeChain>& out);

/// A run of contour segments joined head to tail across the edges they share.
struct ContourChain {
  std::vector<ContourPoint> points;     ///< closed chains do not repeat their first point
  std::vector<std::uint32_t> segments;  ///< segments[i]: the one from points[i] to points[i + 1]
  std::vector<std::uint8_t> reversed;   ///< reversed[i]: that segment runs to -> from here (undirected only)
  bool closed = false;
};

/// Buffers chain_contours reuses across calls, so that chaining a view a frame allocates nothing once warm.
struct ChainScratch {
  std::vector<std::uint32_t> table;        ///< open addressing: segments by their start edge
  std::vector<std::uint32_t> next;         ///< each segment's successor
  std::vector<std::uint32_t> previous;     ///< and its predecessor
  std::vector<std::uint32_t> order;        ///< the segments in chain order
  std::vector<std::uint32_t> chain_first;  ///< where each chain starts in `order`, and its end
  std::vector<std::uint8_t> chain_closed, taken;
  std::vector<std::uint32_t> segment_of_face;  ///< per face, none between calls: its segment, while chaining
};

/// Joins segments whose ends lie on mesh edges into chains. Directed (smooth contours from
/// extract_contours, oriented head to tail): a segment continues with the one that starts on the edge where
/// it ends. Undirected (lines whose segments have no consistent orientation): with any other segment that
/// has an end on that edge, reversed as needed. On a closed manifold mesh every contour chain is a closed
/// loop; chains end at boundary and non-manifold edges. Every segment lies in exactly one chain.
/// Deterministic. `out`'s chains are reused (their buffers kept); `scratch` may be null.
void chain_contours(std::span<const ContourSegment> segments, std::vector<ContourChain>& out,
                    bool directed = true, ChainScratch* scratch = nullptr);

/// The surface that contour segments lie on, with its faces' adjacency.
struct ContourSurface {
  const MeshTopology& topology;
  const FaceAdjacency& adjacency;  ///< face_adjacency(topology)
};

/// The directed chain_contours of segments that lie on `surface`, at most one a face (as extract_contours
/// and LineHierarchy give them): the same chains, each segment's successor found in the face across the
/// edge where it ends, all in parallel, rather than through a table filled segment by segment.
void chain_contours(std::span<const ContourSegment> segments, const ContourSurface& surface,
                    std::vector<ContourChain>& out, ChainScratch* scratch = nullptr);

}  // namespace airbrush
