// The line methods of Renderer, one class each, owning what it keeps between frames (its programs, buffers
// and scratch). Each draws its lines over the shaded frame. Internal to the renderer.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/side_task.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/lines/stroke_strips.h"
#include "airbrush/lines/stroke_tracking.h"
#include "airbrush/lines/view_strokes.h"
#include "airbrush/render/internal/renderer_gl.h"
#include "airbrush/render/renderer.h"

namespace airbrush {

/// What one frame's lines are drawn with.
struct LineFrame {
  const FrameSettings& frame;
  const DrawStyle& style;  ///< the figure's own (the edge-by-edge methods draw every part with it)
  /// The strokes method: each part's style, styles[style_of_part[p]].
  const std::vector<DrawStyle>& styles;
  const std::vector<std::uint32_t>& style_of_part;
  glm::mat4 mvp;    ///< mesh to clip space
  glm::vec3 light;  ///< towards the key light in mesh coordinates, unit (converted once a frame)
  FrameStats& stats;
  bool part_ids;  ///< gl.parts_texture holds each pixel's part this frame
};

class LinePass {
 public:
  explicit LinePass(const RendererGl& gl) : gl_(gl) {}
  virtual ~LinePass() = default;
  LinePass(const LinePass&) = delete;
  LinePass& operator=(const LinePass&) = delete;

  /// Draws the lines of `mesh` over the shaded frame: the resolve framebuffer is bound, premultiplied
  /// blending on, depth writes off; the surface's resolved depth is in gl.depth_texture.
  virtual void draw(const MeshData& mesh, const LineFrame& f) = 0;

 protected:
  const RendererGl& gl_;
};

/// The pass of `method` (cpu, stencil or geometry; strokes have StrokePass).
std::unique_ptr<LinePass> make_edge_line_pass(LineMethod method, const RendererGl& gl);

/// The strokes method: the view's strokes found on the CPU (find_view_strokes) against the surface's
/// read-back depth, each drawn as one soft strip into its kind's layer (MAX blending, so nothing is covered
/// twice), each layer then laid over the frame in draw order. Parts drawn in styles of their own have their
/// strokes found with their settings (over the figure less the other parts, visibility against the whole)
/// and drawn in layers of their own, kind by kind.
class StrokePass : public LinePass {
 public:
  explicit StrokePass(const RendererGl& gl);
  /// Starts finding the chains of `frame`'s view of `mesh` (the part of the stroke search that needs no
  /// depth) on another thread (a SideTask), to run while this one issues the surface pass (llvmpipe sets
  /// its triangles up on this thread, leaving a core idle). draw() takes them, or searches itself where
  /// they were not started or not found in time.
  void start_search(std::shared_ptr<const MeshData> mesh, const FrameSettings& frame,
                    const std::vector<DrawStyle>& styles, const std::vector<std::uint32_t>& style_of_part);
  void draw(const MeshData& mesh, const LineFrame& f) override;
  /// The strokes of the last frame (screen space, that frame's camera).
  const std::vector<Stroke>& strokes() const { return strokes_; }
  void clear() { strokes_.clear(); }

 private:
  /// A view's stroke search: its settings, its chains, and the buffers it keeps from frame to frame.
  struct SearchJob {
    FigureStrokeSearch search;
    ViewStrokeScratch scratch;
    std::vector<StrokeSettings> settings;
    std::vector<std::uint32_t> style_of_part;
  };
  /// A job for `frame` in `styles` (the last frame's, its buffers kept, where it is free).
  std::shared_ptr<SearchJob> search_job(const FrameSettings& frame, const std::vector<DrawStyle>& styles,
                                        const std::vector<std::uint32_t>& style_of_part);
  /// The resolved surface depth as eye-space depths, for the strokes' visibility.
  void read_depth(const Camera& camera, bool part_ids);
  /// Each stroke's strip, kind by kind in draw order and style by style within a kind, into
  /// strip_vertices_; their draws into firsts_ and counts_, a layer per kind and style.
  void build_strips(const LineFrame& f, const BoundingSphere& bounds);
  /// One layer drawn and laid over the frame.
  struct Layer {
    StrokeKind kind;
    std::uint32_t style;
    std::size_t begin, end;  ///< its draws in firsts_ and counts_
  };
  void draw_layer(const LineFrame& f, const Layer& layer);
  /// layer_ (zeroed) and its framebuffers at width x height, made again where the size changed.
  void ensure_layer(int width, int height);
  /// The GL texture of a look's stroke texture (StrokeLook::texture), made on first use.
  GLuint stroke_texture(const std::string& spec);
  /// Gives the frame's strokes their ids and u, carried by the frame's tracker (FrameSettings::tracker)
  /// where it has one and `tracked` (the look textures its strokes or keeps vanishing ones on: these are
  /// added); else none (u is then each stroke's arc length).
  void number_strokes(const MeshData& mesh, const LineFrame& f, bool tracked);

  GlProgramVariants program_;  ///< stroke_fs, with the texture where the layer's look has one
  GlProgram composite_;
  GlVertexArray vao_;
  GlBuffer vertices_;
  DepthRaster depth_;
  std::vector<float> depth_readback_;
  std::vector<std::uint32_t> parts_readback_;
  std::vector<Stroke> strokes_;
  std::vector<StripVertex> strip_vertices_;
  std::vector<GLint> firsts_;
  std::vector<GLsizei> counts_;
  std::vector<Layer> layers_;
  ScreenTiles tiles_;  ///< a layer's tiles, where it is laid over the frame
  /// A kind's coverage (RGBA16F: coverage, warm part, cool part), zero between layers; drawn through
  /// layer_fbo_, laid over the frame (and zeroed) through compose_fbo_ (the frame's color, then it).
  GlTexture layer_;
  GlFramebuffer layer_fbo_, compose_fbo_;
  int layer_width_ = 0, layer_height_ = 0;
  StrokeTracker tracker_;
  int tracked_frame_ = -2;                                   ///< the sequence frame the tracker saw last
  std::vector<std::pair<std::string, GlTexture>> textures_;  ///< stroke textures by spec, made on use
  std::shared_ptr<SearchJob> last_search_;                   ///< the last frame's, free again
  SideTask<std::shared_ptr<SearchJob>> search_;              ///< start_search's
};

}  // namespace airbrush
