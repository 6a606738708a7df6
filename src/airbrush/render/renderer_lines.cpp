// The three line methods of Renderer.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "airbrush/render/renderer.h"
#include "airbrush/render/renderer_gl.h"

namespace airbrush {
namespace {

// Draw order: valleys first (cool), then ridges (warm), silhouettes (cool under warm), boundaries and
// non-manifold edges.
constexpr LineKind kDrawOrder[] = {LineKind::valley,          LineKind::ridge,    LineKind::silhouette_cool,
                                   LineKind::silhouette_warm, LineKind::boundary, LineKind::nonmanifold};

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

}  // namespace

void Renderer::set_line_uniforms(const GlProgram& program, const FrameSettings& frame, const glm::mat4& mvp) {
  program.use();
  float color[3 * kLineKindCount], width[kLineKindCount], opacity[kLineKindCount], softness[kLineKindCount];
  for (std::size_t k = 0; k < kLineKindCount; ++k) {
    const LineStyle& s = style_.lines[k];
    color[3 * k] = s.color.x, color[3 * k + 1] = s.color.y, color[3 * k + 2] = s.color.z;
    width[k] = s.width;
    opacity[k] = s.enabled ? s.opacity : 0.0f;
    softness[k] = s.softness;
  }
  glUniformMatrix4fv(program.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform2f(program.uniform("u_viewport"), float(frame.camera.width), float(frame.camera.height));
  glUniform3fv(program.uniform("u_color"), kLineKindCount, color);
  glUniform1fv(program.uniform("u_width"), kLineKindCount, width);
  glUniform1fv(program.uniform("u_opacity"), kLineKindCount, opacity);
  glUniform1fv(program.uniform("u_softness"), kLineKindCount, softness);
  const Camera& cam = frame.camera;
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, gl_->depth_texture_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(program.uniform("u_depth"), 1);
  glUniform2f(program.uniform("u_near_far"), cam.near_plane, cam.far_plane);
  glUniform1i(program.uniform("u_orthographic"), cam.orthographic);
  glUniform1f(program.uniform("u_depth_tolerance"), kLineDepthTolerance * cam.radius);
}

void Renderer::draw_cpu_lines(const FrameSettings& frame, const glm::mat4& mvp) {
  const MeshTopology& t = topology();
  LineParams params;
  params.light = frame.camera.eye_to_mesh(frame.light_eye);
  params.crease_degrees = style_.crease_degrees;
  // The hierarchy is built on the first frame that needs it (the GPU methods never do).
  mesh_->search().lines(frame.camera.line_view(), params, lines_cache_, hierarchy_scratch_);

  // Chains of edges, straight runs as one segment (within a third of a pixel, and a fraction of the depth
  // test's tolerance).
  const Camera& cam = frame.camera;
  StrokeParams stroke;
  stroke.view = cam.view;
  stroke.projection = cam.projection;
  stroke.viewport = glm::vec2(cam.width, cam.height);
  stroke.depth_tolerance = 0.25f * kLineDepthTolerance * cam.radius;
  for (std::size_t k = 0; k < kLineKindCount; ++k)
    if (!style_.lines[k].enabled || style_.lines[k].opacity <= 0.0f) lines_cache_.edges[k].clear();
  build_strokes(lines_cache_, t.positions, stroke, strokes_, stroke_scratch_);

  // One buffer of clip-space endpoints, kinds one after another in draw order.
  segment_endpoints_.clear();
  std::size_t first[kLineKindCount] = {}, count[kLineKindCount] = {};
  for (LineKind kind : kDrawOrder) {
    const auto k = static_cast<std::size_t>(kind);
    first[k] = segment_endpoints_.size() / 2;
    segment_endpoints_.insert(segment_endpoints_.end(), strokes_.segments[k].begin(),
                              strokes_.segments[k].end());
    count[k] = strokes_.segments[k].size() / 2;
    stats_.per_kind[k] = lines_cache_.edges[k].size();
    stats_.lines_drawn += lines_cache_.edges[k].size();
    stats_.segments_drawn += count[k];
  }
  if (segment_endpoints_.empty()) return;
  glBindBuffer(GL_TEXTURE_BUFFER, gl_->line_endpoints_);
  glBufferData(GL_TEXTURE_BUFFER, segment_endpoints_.size() * sizeof(glm::vec4), segment_endpoints_.data(),
               GL_STREAM_DRAW);
  set_line_uniforms(gl_->lines_, frame, mvp);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_BUFFER, gl_->line_endpoints_texture_);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, gl_->line_endpoints_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(gl_->lines_.uniform("u_endpoints"), 2);
  glBindVertexArray(gl_->line_vao_);
  for (LineKind kind : kDrawOrder) {
    const auto k = static_cast<std::size_t>(kind);
    if (count[k] == 0) continue;
    glUniform1i(gl_->lines_.uniform("u_kind"), static_cast<int>(k));
    glUniform1i(gl_->lines_.uniform("u_first"), static_cast<int>(first[k]));
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(6 * count[k]));
  }
  glBindVertexArray(0);
}

void Renderer::draw_geometry_lines(const FrameSettings& frame, const glm::mat4& mvp) {
  const MeshTopology& t = topology();
  if (!gl_->adjacency_vao_) {
    const std::vector<std::uint32_t> adj = adjacency_indices(t);
    gl_->adjacency_vao_ = GlVertexArray::make();
    glBindVertexArray(gl_->adjacency_vao_);
    glBindBuffer(GL_ARRAY_BUFFER, gl_->positions_);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    gl_->adjacency_indices_ = GlBuffer::make();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->adjacency_indices_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, adj.size() * sizeof(std::uint32_t), adj.data(), GL_STATIC_DRAW);
  }
  set_line_uniforms(gl_->gpu_lines_, frame, mvp);
  const Camera& cam = frame.camera;
  glUniform3fv(gl_->gpu_lines_.uniform("u_eye"), 1, glm::value_ptr(cam.eye));
  glUniform3fv(gl_->gpu_lines_.uniform("u_forward"), 1, glm::value_ptr(cam.forward));
  const glm::vec3 light = cam.eye_to_mesh(frame.light_eye);
  glUniform3fv(gl_->gpu_lines_.uniform("u_light"), 1, glm::value_ptr(light));
  glUniform1f(gl_->gpu_lines_.uniform("u_crease_cos"),
              std::cos(style_.crease_degrees * 3.14159265f / 180.0f));
  glBindVertexArray(gl_->adjacency_vao_);
  // Three passes keep the draw order: valleys, then ridges, then silhouettes and boundaries.
  auto bit = [](LineKind k) { return 1 << static_cast<int>(k); };
  const int passes[] = {
      bit(LineKind::valley), bit(LineKind::ridge),
      bit(LineKind::silhouette_cool) | bit(LineKind::silhouette_warm) | bit(LineKind::boundary)};
  for (int kinds : passes) {
    int enabled = 0;
    for (std::size_t k = 0; k < kLineKindCount; ++k)
      if ((kinds >> k) & 1 && style_.lines[k].enabled && style_.lines[k].opacity > 0.0f) enabled |= 1 << k;
    if (!enabled) continue;
    glUniform1i(gl_->gpu_lines_.uniform("u_kinds"), enabled);
    glDrawElements(GL_TRIANGLES_ADJACENCY, static_cast<GLsizei>(6 * t.face_count()), GL_UNSIGNED_INT,
                   nullptr);
  }
  glBindVertexArray(0);
}

void Renderer::draw_stencil_lines(const FrameSettings& frame, const glm::mat4& mvp) {
  // Gooch et al. 1999 / Raskar and Cohen 1999: over the surface (already pushed back by polygon offset), the
  // back faces are drawn as wide lines; only where they peek out at the silhouette do they pass the depth
  // test. The stencil lets each pixel take the line color once, however many back-face edges cover it.
  const LineStyle& warm = style_.line(LineKind::silhouette_warm);
  const LineStyle& cool = style_.line(LineKind::silhouette_cool);
  if ((!warm.enabled || warm.opacity <= 0) && (!cool.enabled || cool.opacity <= 0)) return;
  // Multisampled, against the surface's own depth: the lines go into the multisampled color (its normals are
  // resolved and used by now), cleared to transparent, and are then resolved and laid over the frame.
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo_);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glStencilMask(0xFF);
  glClearStencil(0);
  glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  set_line_uniforms(gl_->stencil_, frame, mvp);
  const glm::vec3 light = frame.camera.eye_to_mesh(frame.light_eye);
  glUniform3fv(gl_->stencil_.uniform("u_light"), 1, glm::value_ptr(light));
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  glLineWidth(std::clamp(0.5f * (warm.width + cool.width), 1.0f, range[1]));
  glGetError();  // a forward-compatible context refuses wide lines; they are then one pixel wide
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  // Pull the back-face lines towards the viewer by their depth slope (steep at the silhouette), so the half
  // of each wide line that lies over the front surface shows too.
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-kStencilOffsetFactor, -kStencilOffsetUnits);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_EQUAL, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glBindVertexArray(gl_->vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * topology().face_count()), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glLineWidth(1.0f);
  const int w = frame.camera.width, h = frame.camera.height;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->msaa_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->normals_fbo_);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_fbo_);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_->composite_.use();
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, gl_->normals_texture_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(gl_->composite_.uniform("u_overlay"), 1);
  draw_full_screen();
}

}  // namespace airbrush
