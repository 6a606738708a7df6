// The strokes line method of Renderer: the lines of the view chained into strokes on the CPU, their
// visibility sampled against the surface's resolved depth, each drawn as one soft strip into its kind's layer
// (MAX blending, so nothing is covered twice), each layer then laid over the frame in draw order.
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "airbrush/look/look_strokes.h"
#include "airbrush/render/renderer.h"
#include "airbrush/render/renderer_gl.h"

namespace airbrush {

void Renderer::read_depth(const Camera& cam, DepthRaster& out) {
  const int w = cam.width, h = cam.height;
  depth_readback_.resize(std::size_t(w) * h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->depth_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth_readback_.data());
  out.width = w, out.height = h;
  out.depth.resize(std::size_t(w) * h);
  const float n = cam.near_plane, f = cam.far_plane;
  // GL's rows run bottom-up; the raster's top-down. Window depth 1 is the cleared background.
  for (int y = 0; y < h; ++y) {
    const float* src = &depth_readback_[std::size_t(h - 1 - y) * w];
    float* dst = &out.depth[std::size_t(y) * w];
    for (int x = 0; x < w; ++x) {
      const float d = src[x];
      const float z = 2.0f * d - 1.0f;
      dst[x] = d >= 1.0f          ? DepthRaster::kEmpty
               : cam.orthographic ? 0.5f * (z * (f - n) + (f + n))
                                  : 2.0f * n * f / (f + n - z * (f - n));
    }
  }
}

void Renderer::draw_strokes(const FrameSettings& frame) {
  const Camera& cam = frame.camera;
  const StrokeLook& sl = style_.strokes;
  StrokeSettings settings = stroke_settings(style_);
  settings.keep_hidden = settings.keep_hidden || frame.keep_hidden_strokes;
  read_depth(cam, stroke_depth_);
  find_view_strokes(*mesh_, cam, frame.light_eye, settings, &stroke_depth_, SearchMethod::hierarchy,
                    view_strokes_, nullptr, &view_stroke_scratch_);
  if (frame.strokes_as_vectors) return;  // found for an exporter, drawn by it

  // Every stroke's strip, kind by kind in draw order, into one buffer.
  strip_vertices_.clear();
  std::vector<GLint> firsts;
  std::vector<GLsizei> counts;
  std::size_t kind_begin[kStrokeKindCount + 1] = {};
  std::size_t order = 0;
  for (StrokeKind k : kStrokeDrawOrder) {
    const StrokeStyle style = stroke_style(style_, k, -(cam.view * glm::vec4(bounds().center, 1.0f)).z);
    kind_begin[order] = counts.size();
    StrokeStyle hidden = style;  // hidden parts, when drawn: faint
    hidden.cool_opacity *= sl.hidden_opacity, hidden.warm_opacity *= sl.hidden_opacity;
    hidden.dash_pixels = sl.hidden_dash_pixels;
    for (const Stroke& s : view_strokes_) {
      if (s.kind != k || (!s.visible && !(sl.hidden_opacity > 0.0f))) continue;
      const std::size_t first = strip_vertices_.size();
      const std::size_t n = append_stroke_strip(s, s.visible ? style : hidden, strip_vertices_);
      if (n == 0) continue;
      firsts.push_back(static_cast<GLint>(first));
      counts.push_back(static_cast<GLsizei>(n));
      ++stats_.strokes_drawn;
      ++stats_.strokes_per_kind[static_cast<std::size_t>(k)];
      stats_.stroke_points += s.points.size();
    }
    ++order;
  }
  kind_begin[order] = counts.size();
  if (strip_vertices_.empty()) return;

  glBindBuffer(GL_ARRAY_BUFFER, gl_->stroke_vertices_);
  glBufferData(GL_ARRAY_BUFFER, strip_vertices_.size() * sizeof(StripVertex), strip_vertices_.data(),
               GL_STREAM_DRAW);
  const int w = cam.width, h = cam.height;
  glEnable(GL_SCISSOR_TEST);
  for (std::size_t o = 0; o < order; ++o) {
    const std::size_t begin = kind_begin[o], end = kind_begin[o + 1];
    if (begin == end) continue;
    // Only the kind's strips' screen rectangle is cleared, drawn and laid over the frame (full-screen passes
    // cost the most on a software rasterizer).
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (std::size_t v = std::size_t(firsts[begin]); v < std::size_t(firsts[end - 1] + counts[end - 1]); ++v)
      lo = glm::min(lo, strip_vertices_[v].position), hi = glm::max(hi, strip_vertices_[v].position);
    const int x0 = std::clamp(int(std::floor(lo.x)) - 1, 0, w),
              x1 = std::clamp(int(std::ceil(hi.x)) + 1, 0, w);
    const int y0 = std::clamp(h - int(std::ceil(hi.y)) - 1, 0, h),
              y1 = std::clamp(h - int(std::floor(lo.y)) + 1, 0, h);
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(x0, y0, x1 - x0, y1 - y0);
    // The kind's layer (the normals' texture, done with once the surface is shaded), coverage by MAX.
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->normals_fbo_);
    glViewport(0, 0, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBlendEquation(GL_MAX);
    glBlendFunc(GL_ONE, GL_ONE);
    gl_->stroke_program_.use();
    glUniform2f(gl_->stroke_program_.uniform("u_viewport"), float(w), float(h));
    glBindVertexArray(gl_->stroke_vao_);
    glMultiDrawArrays(GL_TRIANGLE_STRIP, firsts.data() + begin, counts.data() + begin,
                      static_cast<GLsizei>(end - begin));
    glBindVertexArray(0);
    // Over the frame, premultiplied.
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_fbo_);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl_->stroke_composite_.use();
    const auto [cool, warm] = stroke_line_styles(style_, kStrokeDrawOrder[o]);
    glUniform3fv(gl_->stroke_composite_.uniform("u_warm_color"), 1, glm::value_ptr(warm.color));
    glUniform3fv(gl_->stroke_composite_.uniform("u_cool_color"), 1, glm::value_ptr(cool.color));
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, gl_->normals_texture_);
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(gl_->stroke_composite_.uniform("u_layer"), 1);
    draw_full_screen();
  }
  glDisable(GL_SCISSOR_TEST);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  stats_.lines_drawn = stats_.stroke_points;
  stats_.segments_drawn = stats_.strokes_drawn;
}

}  // namespace airbrush
