// ScreenTiles: which 16x16-pixel tiles of a frame something may cover, marked from the screen rectangles
// of what is drawn, and the marked tiles as rectangles (runs along each row) for a full-screen pass to
// cover instead of the whole frame. A software rasterizer's full-screen passes cost by the pixel, and a
// figure covers a fifth of a portrait's frame: the shade pass and the strokes' layers run on its tiles alone.
// No GL here: the passes draw the rectangles (internal/tile_quads.h).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "airbrush/lines/camera.h"

namespace airbrush {

class ScreenTiles {
 public:
  static constexpr int kTile = 16;  ///< pixels a side

  /// A frame of width x height pixels, nothing marked (reset() to use it for another frame: its memory is
  /// kept).
  ScreenTiles(int width = 1, int height = 1) { reset(width, height); }
  void reset(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Marks every tile that the pixel rectangle [lo, hi] (window pixels, either y direction, any values:
  /// clamped to the frame) touches, with one pixel to spare on every side.
  void mark(glm::vec2 lo, glm::vec2 hi);
  /// Marks every tile (a pass over the whole frame).
  void mark_all();
  /// Marks the tiles that the triangles of `triangles` (indices into `positions`) may cover, drawn with
  /// `mesh_to_clip` into this frame (GL window pixels, y up): each triangle's screen rectangle, in
  /// parallel. A vertex behind the eye marks every tile. Exact, for a light mesh.
  void mark_triangles(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                      const glm::mat4& mesh_to_clip);
  /// Marks the tiles that a mesh may cover as `cam` draws it (GL window pixels, y up), in parallel: around
  /// each vertex i, the screen disk of the ball of radius reach[i] about it (its longest edge: every triangle
  /// lies in the balls of its vertices), each vertex a few tiles at most on a dense mesh. A ball that holds
  /// the eye marks every tile. Cheaper than mark_triangles on a dense mesh (a vertex pass, in order), and
  /// as tight where edges are a few pixels long.
  void mark_vertex_balls(const std::vector<glm::vec3>& positions, const std::vector<float>& reach,
                         const Camera& cam);
  /// reach[i] for mark_vertex_balls: the longest edge of `triangles` at each vertex of `positions`.
  static std::vector<float> longest_edges(const std::vector<glm::vec3>& positions,
                                          const std::vector<glm::uvec3>& triangles);
  /// The fraction of the tiles marked.
  double marked_fraction() const;
  /// The marked tiles as rectangles in window pixels, x0, y0, x1, y1 each, clamped to the frame: each row's
  /// runs of marked tiles, a run one rectangle.
  std::vector<glm::ivec4> rectangles() const;

 private:
  void mark_tiles(int tx0, int ty0, int tx1, int ty1);  // inclusive tile ranges, clamped

  int width_ = 0, height_ = 0, columns_ = 0, rows_ = 0;
  std::vector<std::uint8_t> marked_;  // row-major, rows_ x columns_
  std::vector<glm::vec2> projected_;  // mark_triangles' scratch: each position's window x and y
};

}  // namespace airbrush
