// The strokes line method (StrokePass): the lines of the view chained into strokes on the CPU, their
// visibility sampled against the surface's resolved depth, each drawn as one soft strip into its kind's layer
// (MAX blending, so nothing is covered twice), each layer then laid over the frame in draw order.
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "airbrush/core/error.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/look/look_strokes.h"
#include "airbrush/look/stroke_texture.h"
#include "airbrush/render/internal/line_passes.h"
#include "airbrush/shaders/stroke_composite_fs_glsl.h"
#include "airbrush/shaders/stroke_fs_glsl.h"
#include "airbrush/shaders/stroke_vs_glsl.h"
#include "airbrush/shaders/tiles_vs_glsl.h"

namespace airbrush {

StrokePass::StrokePass(const RendererGl& gl)
    : LinePass(gl),
      program_("strokes", k_stroke_vs_glsl, k_stroke_fs_glsl),
      composite_("stroke_composite", k_tiles_vs_glsl, k_stroke_composite_fs_glsl),
      vao_(GlVertexArray::make()),
      vertices_(GlBuffer::make()) {
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(StripVertex), nullptr);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(StripVertex),
                        reinterpret_cast<const void*>(offsetof(StripVertex, across)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(StripVertex),
                        reinterpret_cast<const void*>(offsetof(StripVertex, warm)));
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(StripVertex),
                        reinterpret_cast<const void*>(offsetof(StripVertex, one_sided)));
  glVertexAttribPointer(4, 2, GL_FLOAT, GL_FALSE, sizeof(StripVertex),
                        reinterpret_cast<const void*>(offsetof(StripVertex, arc)));
  for (GLuint a = 0; a < 5; ++a) glEnableVertexAttribArray(a);
  glBindVertexArray(0);
}

void StrokePass::read_depth(const Camera& cam, bool part_ids) {
  const int w = cam.width, h = cam.height;
  depth_readback_.resize(std::size_t(w) * h);
  // The eye distances the shade pass drew beside the picture (DepthRaster::kEmpty where no surface).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_.resolve_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, depth_readback_.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  depth_.width = w, depth_.height = h;
  depth_.depth.resize(std::size_t(w) * h);
  // GL's rows run bottom-up; the raster's top-down.
  for (int y = 0; y < h; ++y)
    std::copy_n(&depth_readback_[std::size_t(h - 1 - y) * w], w, &depth_.depth[std::size_t(y) * w]);
  // A figure of several parts: each pixel's part too, so that one part hides another's strokes.
  depth_.part.clear();
  if (!part_ids) return;
  parts_readback_.resize(std::size_t(w) * h);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_.parts_fbo);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, parts_readback_.data());
  depth_.part.resize(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    std::copy_n(&parts_readback_[std::size_t(h - 1 - y) * w], w, &depth_.part[std::size_t(y) * w]);
}

namespace {

// Whether `styles` texture their strokes or keep vanishing ones on, which tracks them through a sequence.
bool tracks_strokes(const std::vector<DrawStyle>& styles) {
  bool textured = false;
  for (const DrawStyle& style : styles)
    textured = textured || !style.strokes.texture.empty() || style.strokes.persist_frames > 0;
  return textured;
}

}  // namespace

std::shared_ptr<StrokePass::SearchJob> StrokePass::search_job(
    const FrameSettings& frame, const std::vector<DrawStyle>& styles,
    const std::vector<std::uint32_t>& style_of_part) {
  std::shared_ptr<SearchJob> job = last_search_ ? std::move(last_search_) : std::make_shared<SearchJob>();
  const bool textured = tracks_strokes(styles);
  job->settings.clear();
  for (const DrawStyle& style : styles) {
    job->settings.push_back(stroke_settings(style));
    job->settings.back().keep_hidden = job->settings.back().keep_hidden || frame.keep_hidden_strokes;
    job->settings.back().surface_points = textured && frame.tracker;
  }
  job->style_of_part = style_of_part;
  return job;
}

void StrokePass::start_search(std::shared_ptr<const MeshData> mesh, const FrameSettings& frame,
                              const std::vector<DrawStyle>& styles,
                              const std::vector<std::uint32_t>& style_of_part) {
  search_.start([job = search_job(frame, styles, style_of_part), mesh = std::move(mesh),
                 camera = frame.camera, light = frame.light_eye] {
    job->search.search(*mesh, camera, light, job->settings, job->style_of_part, SearchMethod::hierarchy,
                       &job->scratch);
    return job;
  });
}

void StrokePass::draw(const MeshData& mesh, const LineFrame& f) {
  read_depth(f.frame.camera, f.part_ids && mesh.topology().parts.size() > 1);
  gl_.timer.end("strokes: read depth");
  // Strokes are tracked through a sequence where the look textures them or keeps vanishing ones on.
  const bool textured = tracks_strokes(f.styles);
  std::optional<std::shared_ptr<SearchJob>> taken = search_.take();
  std::shared_ptr<SearchJob> job = taken ? std::move(*taken) : nullptr;
  if (!job) {  // not started while the surface was drawn, or not done in time: here, on every core
    job = search_job(f.frame, f.styles, f.style_of_part);
    job->search.search(mesh, f.frame.camera, f.frame.light_eye, job->settings, job->style_of_part,
                       SearchMethod::hierarchy, &job->scratch);
  }
  job->search.strokes(&depth_, strokes_, nullptr, &job->scratch);
  last_search_ = std::move(job);
  number_strokes(mesh, f, textured);  // tracked, where textured or persisting
  gl_.timer.end("strokes: find, chain, track");
  if (f.frame.strokes_as_vectors) return;  // found for an exporter, drawn by it
  build_strips(f, mesh.bounds());
  if (strip_vertices_.empty()) return;
  glBindBuffer(GL_ARRAY_BUFFER, vertices_);
  glBufferData(GL_ARRAY_BUFFER, strip_vertices_.size() * sizeof(StripVertex), strip_vertices_.data(),
               GL_STREAM_DRAW);
  for (const Layer& layer : layers_) draw_layer(f, layer);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.timer.end("strokes: draw, lay over");
  f.stats.lines_drawn = f.stats.stroke_points;
  f.stats.segments_drawn = f.stats.strokes_drawn;
}

void StrokePass::build_strips(const LineFrame& f, const BoundingSphere& bounds) {
  const float depth_reference = -(f.frame.camera.view * glm::vec4(bounds.center, 1.0f)).z;
  strip_vertices_.clear();
  firsts_.clear();
  counts_.clear();
  layers_.clear();
  for (StrokeKind k : kStrokeDrawOrder)
    for (std::uint32_t g = 0; g < f.styles.size(); ++g) {
      const DrawStyle& draw = f.styles[g];
      const StrokeLook& sl = draw.strokes;
      const StrokeStyle style = stroke_style(draw, k, depth_reference);
      StrokeStyle hidden = style;  // hidden parts, when drawn: faint
      hidden.cool_opacity *= sl.hidden_opacity, hidden.warm_opacity *= sl.hidden_opacity;
      // Dashed, or marked (negative) so that the visible strokes' texture passes them by.
      hidden.dash_pixels = sl.hidden_dash_pixels > 0.0f ? sl.hidden_dash_pixels : -1.0f;
      Layer layer{k, g, counts_.size(), 0};
      for (const Stroke& s : strokes_) {
        if (s.kind != k || f.style_of_part[s.part] != g || (!s.visible && !(sl.hidden_opacity > 0.0f)))
          continue;
        const std::size_t first = strip_vertices_.size();
        const std::size_t n = append_stroke_strip(s, s.visible ? style : hidden, strip_vertices_);
        if (n == 0) continue;
        firsts_.push_back(static_cast<GLint>(first));
        counts_.push_back(static_cast<GLsizei>(n));
        ++f.stats.strokes_drawn;
        ++f.stats.strokes_per_kind[static_cast<std::size_t>(k)];
        f.stats.stroke_points += s.points.size();
      }
      layer.end = counts_.size();
      if (layer.end > layer.begin) layers_.push_back(layer);
    }
}

void StrokePass::draw_layer(const LineFrame& f, const Layer& layer) {
  const std::size_t begin = layer.begin, end = layer.end;
  const int w = f.frame.camera.width, h = f.frame.camera.height;
  // The layer's tiles, those its strips' triangles touch (a tenth of its rectangle or less): only they are
  // cleared, drawn and laid over the frame (full-screen work costs by the pixel on a software rasterizer:
  // a silhouette layer's rectangle, cleared, cost the head 7 ms at 1920x1080).
  ScreenTiles& tiles = tiles_;
  tiles.reset(w, h);
  for (std::size_t s = begin; s < end; ++s)
    for (GLint v = firsts_[s]; v + 2 < firsts_[s] + counts_[s]; ++v) {
      const glm::vec2 a = strip_vertices_[std::size_t(v)].position,
                      b = strip_vertices_[std::size_t(v) + 1].position,
                      c = strip_vertices_[std::size_t(v) + 2].position;
      const glm::vec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
      tiles.mark({lo.x, float(h) - hi.y}, {hi.x, float(h) - lo.y});  // y down to GL's y up
    }
  const std::vector<glm::ivec4> rectangles = tiles.rectangles();
  if (rectangles.empty()) return;
  gl_.add_drawn(rectangles);
  // The strips' coverage by MAX into the layer, which is zero everywhere between layers: the lay-over
  // below zeroes each pixel it reads.
  ensure_layer(w, h);
  glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo_);
  glViewport(0, 0, w, h);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  glBlendFunc(GL_ONE, GL_ONE);
  const StrokeLook& look = f.styles[layer.style].strokes;
  const bool textured = !look.texture.empty();
  const GlProgram& program = program_.get(textured ? "#define TEXTURED 1\n" : "#define TEXTURED 0\n");
  program.use();
  glUniform2f(program.uniform("u_viewport"), float(w), float(h));
  if (textured) {
    glUniform1f(program.uniform("u_texture_period"), look.texture_period_pixels);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, stroke_texture(look.texture));
    glActiveTexture(GL_TEXTURE0);
    glUniform1i(program.uniform("u_texture"), 2);
  }
  glBindVertexArray(vao_);
  glMultiDrawArrays(GL_TRIANGLE_STRIP, firsts_.data() + begin, counts_.data() + begin,
                    static_cast<GLsizei>(end - begin));
  glBindVertexArray(0);
  // Over the frame, premultiplied, on the same tiles; each pixel's layer zeroed in the same pass (a
  // fragment may read the texel it alone writes, GL 4.5's texture barrier rules): a pass of its own to
  // zero the tiles cost the dragon's contour layer 1.5 ms.
  glBindFramebuffer(GL_FRAMEBUFFER, compose_fbo_);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, both);
  glDisablei(GL_BLEND, 1);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  composite_.use();
  const auto [cool, warm] = stroke_line_styles(f.styles[layer.style], layer.kind);
  glUniform3fv(composite_.uniform("u_warm_color"), 1, glm::value_ptr(warm.color));
  glUniform3fv(composite_.uniform("u_cool_color"), 1, glm::value_ptr(cool.color));
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, layer_);
  glActiveTexture(GL_TEXTURE0);
  glUniform1i(composite_.uniform("u_layer"), 1);
  gl_.tile_quads.draw(rectangles, w, h);
  glEnablei(GL_BLEND, 1);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_.resolve_fbo);
}

void StrokePass::ensure_layer(int w, int h) {
  if (w == layer_width_ && h == layer_height_) return;
  if (!layer_)
    layer_ = GlTexture::make(), layer_fbo_ = GlFramebuffer::make(), compose_fbo_ = GlFramebuffer::make();
  glBindTexture(GL_TEXTURE_2D, layer_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, w, h, 0, GL_RGBA, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, layer_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, layer_, 0);
  const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, zero);  // once: from here on each lay-over leaves it zero
  glBindFramebuffer(GL_FRAMEBUFFER, compose_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, gl_.resolve_color, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, layer_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL", "the strokes' lay-over framebuffer is incomplete", Error::Kind::internal);
  layer_width_ = w, layer_height_ = h;
}

GLuint StrokePass::stroke_texture(const std::string& spec) {
  for (const auto& [name, texture] : textures_)
    if (name == spec) return texture;
  const StrokeTexture t = load_stroke_texture(spec);
  GlTexture texture = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R16F, t.width, t.height, 0, GL_RED, GL_FLOAT, t.coverage.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  // Along the stroke the pattern repeats; across, it ends at the stroke's sides.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  textures_.emplace_back(spec, std::move(texture));
  return textures_.back().second;
}

void StrokePass::number_strokes(const MeshData& mesh, const LineFrame& f, bool tracked) {
  if (!tracked || !f.frame.tracker) return;  // u is then each stroke's arc length (stroke_strips.h)
  StrokeTracker& tracker = *f.frame.tracker;
  TrackingSettings settings = tracker.settings();
  settings.persist_frames = f.style.strokes.persist_frames;
  tracker.set_settings(settings);
  tracker.track(strokes_, f.frame.camera, &mesh.topology().positions, &depth_);
}

}  // namespace airbrush
