// The line methods of Renderer that draw edges: cpu (found on the CPU, drawn edge by edge), stencil (back
// faces as wide lines over the offset surface) and geometry (found by a geometry shader).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "airbrush/lines/line_segments.h"
#include "airbrush/render/internal/line_passes.h"
#include "airbrush/shaders/composite_fs_glsl.h"
#include "airbrush/shaders/gpu_lines_gs_glsl.h"
#include "airbrush/shaders/gpu_lines_vs_glsl.h"
#include "airbrush/shaders/line_common_glsl.h"
#include "airbrush/shaders/line_fs_glsl.h"
#include "airbrush/shaders/line_vs_glsl.h"
#include "airbrush/shaders/present_vs_glsl.h"
#include "airbrush/shaders/stencil_fs_glsl.h"
#include "airbrush/shaders/stencil_vs_glsl.h"

namespace airbrush {
namespace {

// Draw order: valleys first (cool), then ridges (warm), silhouettes (cool under warm), boundaries and
// non-manifold edges.
constexpr LineKind kDrawOrder[] = {LineKind::valley,       LineKind::ridge,    LineKind::contour_cool,
                                   LineKind::contour_warm, LineKind::boundary, LineKind::nonmanifold};

constexpr float kStencilOffsetFactor = 2.0f, kStencilOffsetUnits = 8.0f;
// How far (as a fraction of the bounding radius) a line's centre may lie behind the surface and still show.
constexpr float kLineDepthTolerance = 0.015f;

// For each face, its three vertices interleaved with the far vertex across each edge
// (GL_TRIANGLES_ADJACENCY); a boundary or non-manifold edge repeats the face's own third vertex, which the
// shader reads as a boundary.
std::vector<std::uint32_t> adjacency_indices(const MeshTopology& t) {
  std::vector<std::uint32_t> adj(6 * t.face_count());
  for (std::size_t f = 0; f < t.face_count(); ++f)
    for (int k = 0; k < 3; ++k) {
      adj[6 * f + 2 * k] = t.triangles[f][k];
      adj[6 * f + 2 * k + 1] = t.triangles[f][(k + 2) % 3];
    }
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    const glm::uvec2 faces = t.edge_faces[e];
    if (faces.y >= kNonmanifoldEdge) continue;
    const glm::uvec2 ev = t.edge_vertices[e];
    for (int side = 0; side < 2; ++side) {
      const std::uint32_t f = faces[side], g = faces[1 - side];
      const glm::uvec3 tg = t.triangles[g];
      const std::uint32_t far = (tg.x != ev.x && tg.x != ev.y)   ? tg.x
                                : (tg.y != ev.x && tg.y != ev.y) ? tg.y
                                                                 : tg.z;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = t.triangles[f][k], b = t.triangles[f][(k + 1) % 3];
        if ((a == ev.x && b == ev.y) || (a == ev.y && b == ev.x)) adj[6 * f + 2 * k + 1] = far;
      }
    }
  }
  return adj;
}

// The line styles of `f` and the view, for a program that draws LineKind-indexed edges (line_common.glsl).
void set_line_uniforms(const GlProgram& program, const RendererGl& gl, const LineFrame& f) {
  program.use();
  float color[3 * kLineKindCount], width[kLineKindCount], opacity[kLineKindCount], softness[kLineKindCount];
  for (std::size_t k = 0; k < kLineKindCount; ++k) {
    const LineStyle& s = f.style.lines[k];
    color[3 * k] = s.color.x, color[3 * k + 1] = s.color.y, color[3 * k + 2] = s.color.z;
    width[k] = s.width;
    opacity[k] = s.enabled ? s.opacity : 0.0f;
    softness[k] = s.softness;
  }
  const Camera& cam = f.frame.camera;
  glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(f.mvp));
  glUniform2f(program.uniform("u_viewport"), float(cam.width), float(cam.height));
  glUniform3fv(program.uniform("u_color"), kLineKindCount, color);
  glUniform1fv(program.uniform("u_width"), kLineKindCount, width);
  glUniform1fv(program.uniform("u_opacity"), kLineKindCount, opacity);
  glUniform1fv(program.uniform("u_softness"), kLineKindCount, softness);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, gl.depth_texture);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.uniform("u_depth"), 1);
  glUniform2f(program.uniform("u_near_far"), cam.near_plane, cam.far_plane);
  glUniform1i(program.uniform("u_orthographic"), cam.orthographic);
  glUniform1f(program.uniform("u_depth_tolerance"), kLineDepthTolerance * cam.radius);
}

bool style_drawn(const LineStyle& s) {
  return s.enabled && s.opacity > 0.0f;
}

// cpu: the feature edges found on the CPU (output-sensitively), chained, straight runs joined into one
// segment, each segment two triangles whose clip-space endpoints come from a buffer texture.
class CpuLinePass : public LinePass {
 public:
  explicit CpuLinePass(const RendererGl& gl)
      : LinePass(gl),
        program_("lines", (std::string(k_line_common_glsl) + k_line_vs_glsl).c_str(), k_line_fs_glsl),
        vao_(GlVertexArray::make()),
        endpoints_(GlBuffer::make()),
        endpoints_texture_(GlTexture::make()) {}

  void draw(const MeshData& mesh, const LineFrame& f) override {
    LineParams params;
    params.light = f.light;
    params.crease_degrees = f.style.crease_degrees;
    mesh.search().lines(f.frame.camera.line_view(), params, lines_, scratch_);
    // Chains of edges, straight runs as one segment (within a third of a pixel, and a fraction of the depth
    // test's tolerance).
    const Camera& cam = f.frame.camera;
    SegmentParams segment;
    segment.view = cam.view;
    segment.projection = cam.projection;
    segment.viewport = glm::vec2(cam.width, cam.height);
    segment.depth_tolerance = 0.25f * kLineDepthTolerance * cam.radius;
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      if (!style_drawn(f.style.lines[k])) lines_.edges[k].clear();
    build_segments(lines_, mesh.topology().positions, segment, segments_, segment_scratch_);
    // One buffer of clip-space endpoints, kinds one after another in draw order.
    endpoints_data_.clear();
    std::size_t first[kLineKindCount] = {}, count[kLineKindCount] = {};
    for (LineKind kind : kDrawOrder) {
      const auto k = static_cast<std::size_t>(kind);
      first[k] = endpoints_data_.size() / 2;
      endpoints_data_.insert(endpoints_data_.end(), segments_.endpoints[k].begin(),
                             segments_.endpoints[k].end());
      count[k] = segments_.endpoints[k].size() / 2;
      f.stats.per_kind[k] = lines_.edges[k].size();
      f.stats.lines_drawn += lines_.edges[k].size();
      f.stats.segments_drawn += count[k];
    }
    if (endpoints_data_.empty()) return;
    glBindBuffer(GL_TEXTURE_BUFFER, endpoints_);
    glBufferData(GL_TEXTURE_BUFFER, endpoints_data_.size() * sizeof(glm::vec4), endpoints_data_.data(),
                 GL_STREAM_DRAW);
    set_line_uniforms(program_, gl_, f);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_BUFFER, endpoints_texture_);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, endpoints_);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(program_.uniform("u_endpoints"), 2);
    // No vertex attributes (a core context still needs a vertex array bound).
    glBindVertexArray(vao_);
    for (LineKind kind : kDrawOrder) {
      const auto k = static_cast<std::size_t>(kind);
      if (count[k] == 0) continue;
      glUniform1i(program_.uniform("u_kind"), static_cast<int>(k));
      glUniform1i(program_.uniform("u_first"), static_cast<int>(first[k]));
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * count[k]));
    }
    glBindVertexArray(0);
  }

 private:
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer endpoints_;
  GlTexture endpoints_texture_;
  FeatureLines lines_;
  HierarchyScratch scratch_;
  LineSegments segments_;
  SegmentScratch segment_scratch_;
  std::vector<glm::vec4> endpoints_data_;  ///< two clip-space endpoints per segment, kinds in draw order
};

// geometry: silhouettes, boundaries and creases found on the GPU by a geometry shader over triangles with
// adjacency, a quad per edge.
class GeometryLinePass : public LinePass {
 public:
  explicit GeometryLinePass(const RendererGl& gl)
      : LinePass(gl),
        program_("gpu_lines", k_gpu_lines_vs_glsl, k_line_fs_glsl,
                 (std::string(k_line_common_glsl) + k_gpu_lines_gs_glsl).c_str()) {}

  void draw(const MeshData& mesh, const LineFrame& f) override {
    const MeshTopology& t = mesh.topology();
    if (!vao_) {
      const std::vector<std::uint32_t> adj = adjacency_indices(t);
      vao_ = GlVertexArray::make();
      glBindVertexArray(vao_);
      glBindBuffer(GL_ARRAY_BUFFER, gl_.positions);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      glEnableVertexAttribArray(0);
      indices_ = GlBuffer::make();
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, adj.size() * sizeof(std::uint32_t), adj.data(), GL_STATIC_DRAW);
    }
    set_line_uniforms(program_, gl_, f);
    const Camera& cam = f.frame.camera;
    glUniform3fv(program_.uniform("u_eye"), 1, glm::value_ptr(cam.eye));
    glUniform3fv(program_.uniform("u_forward"), 1, glm::value_ptr(cam.forward));
    glUniform3fv(program_.uniform("u_light"), 1, glm::value_ptr(f.light));
    glUniform1f(program_.uniform("u_crease_cos"), std::cos(f.style.crease_degrees * 3.14159265f / 180.0f));
    glBindVertexArray(vao_);
    // Three passes keep the draw order: valleys, then ridges, then silhouettes and boundaries.
    auto bit = [](LineKind k) { return 1 << static_cast<int>(k); };
    const int passes[] = {
        bit(LineKind::valley), bit(LineKind::ridge),
        bit(LineKind::contour_cool) | bit(LineKind::contour_warm) | bit(LineKind::boundary)};
    for (int kinds : passes) {
      int enabled = 0;
      for (std::size_t k = 0; k < kLineKindCount; ++k)
        if ((kinds >> k) & 1 && style_drawn(f.style.lines[k])) enabled |= 1 << k;
      if (!enabled) continue;
      glUniform1i(program_.uniform("u_kinds"), enabled);
      glDrawElements(GL_TRIANGLES_ADJACENCY, static_cast<GLsizei>(6 * t.face_count()), GL_UNSIGNED_INT,
                     nullptr);
    }
    glBindVertexArray(0);
  }

 private:
  GlProgram program_;
  GlVertexArray vao_;  ///< made on the first frame: positions, with adjacency_indices
  GlBuffer indices_;
};

// stencil: Gooch et al. 1999 / Raskar and Cohen 1999: over the surface (already pushed back by polygon
// offset), the back faces are drawn as wide lines; only where they peek out at the silhouette do they pass
// the depth test. The stencil lets each pixel take the line color once, however many back-face edges cover
// it.
class StencilLinePass : public LinePass {
 public:
  explicit StencilLinePass(const RendererGl& gl)
      : LinePass(gl),
        program_("stencil", k_stencil_vs_glsl, k_stencil_fs_glsl),
        composite_("composite", k_present_vs_glsl, k_composite_fs_glsl) {}

  void draw(const MeshData& mesh, const LineFrame& f) override {
    const LineStyle& warm = f.style.line(LineKind::contour_warm);
    const LineStyle& cool = f.style.line(LineKind::contour_cool);
    if (!style_drawn(warm) && !style_drawn(cool)) return;
    // Multisampled, against the surface's own depth: the lines go into the multisampled color (its normals
    // are resolved and used by now), cleared to transparent, and are then resolved and laid over the frame.
    glBindFramebuffer(GL_FRAMEBUFFER, gl_.msaa_fbo);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    set_line_uniforms(program_, gl_, f);
    glUniform3fv(program_.uniform("u_light"), 1, glm::value_ptr(f.light));
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    glLineWidth(std::clamp(0.5f * (warm.width + cool.width), 1.0f, range[1]));
    glGetError();  // a forward-compatible context refuses wide lines; they are then one pixel wide
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    // Pull the back-face lines towards the viewer by their depth slope (steep at the silhouette), so the
    // half of each wide line that lies over the front surface shows too.
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-kStencilOffsetFactor, -kStencilOffsetUnits);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glBindVertexArray(gl_.mesh_vao);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * mesh.topology().face_count()), GL_UNSIGNED_INT,
                   nullptr);
    glBindVertexArray(0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glLineWidth(1.0f);
    const int w = f.frame.camera.width, h = f.frame.camera.height;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_.msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_.normals_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_.resolve_fbo);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    composite_.use();
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gl_.normals_texture);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(composite_.uniform("u_overlay"), 1);
    gl_.draw_full_screen();
  }

 private:
  GlProgram program_, composite_;
};

}  // namespace

std::unique_ptr<LinePass> make_edge_line_pass(LineMethod method, const RendererGl& gl) {
  switch (method) {
    case LineMethod::cpu:
      return std::make_unique<CpuLinePass>(gl);
    case LineMethod::stencil:
      return std::make_unique<StencilLinePass>(gl);
    case LineMethod::geometry:
      return std::make_unique<GeometryLinePass>(gl);
    case LineMethod::strokes:
      break;
  }
  throw Error("line method", "strokes are drawn by StrokePass", Error::Kind::internal);
}

}  // namespace airbrush
