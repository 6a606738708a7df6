#include "airbrush/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/float4.h"
#include "airbrush/core/limits.h"
#include "airbrush/core/parallel.h"
#include "airbrush/geometry/closed_surface.h"
#include "airbrush/image/blur.h"
#include "airbrush/image/color.h"
#include "airbrush/look/look.h"
#include "airbrush/render/internal/line_passes.h"
#include "airbrush/render/internal/renderer_gl.h"
#include "airbrush/shaders/bare_fs_glsl.h"
#include "airbrush/shaders/present_fs_glsl.h"
#include "airbrush/shaders/present_vs_glsl.h"
#include "airbrush/shaders/shade_fs_glsl.h"
#include "airbrush/shaders/shade_vs_glsl.h"
#include "airbrush/shaders/surface_fs_glsl.h"
#include "airbrush/shaders/surface_vs_glsl.h"
#include "airbrush/shading/parameterization.h"
#include "airbrush/shading/post.h"

namespace airbrush {
namespace {

// The surface program's defines for the normals alone (surface_fs.glsl).
const char* const kNoSurfaceExtras = "#define PARTS 0\n#define COLORS 0\n";

}  // namespace

Renderer::Renderer(std::shared_ptr<const MeshData> mesh)
    : mesh_(std::move(mesh)), styles_{default_look()}, gl_(std::make_unique<RendererGl>()) {
  RendererGl& gl = *gl_;
  gl.surface = GlProgramVariants("surface", k_surface_vs_glsl, k_surface_fs_glsl);
  gl.bare = GlProgramVariants("bare", k_surface_vs_glsl, k_bare_fs_glsl);
  gl.present = GlProgram("present", k_present_vs_glsl, k_present_fs_glsl);
  gl.shade = GlProgramVariants("shade", k_shade_vs_glsl, k_shade_fs_glsl);
  gl.present_vao = GlVertexArray::make();

  const MeshTopology& t = mesh_->topology();
  gl.mesh_vao = GlVertexArray::make();
  glBindVertexArray(gl.mesh_vao);
  const auto upload_attribute = [](GLuint location, GlBuffer& buffer, const std::vector<glm::vec3>& data) {
    buffer = GlBuffer::make();
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, data.size() * sizeof(glm::vec3), data.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(location, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(location);
  };
  upload_attribute(0, gl.positions, t.positions);
  upload_attribute(1, gl.normals, t.vertex_normals);
  // Each vertex's part, for the part buffer (a single-part mesh: all 0).
  std::vector<std::uint32_t> part_of_vertex(t.vertex_count());
  for (std::uint32_t v = 0; v < t.vertex_count(); ++v) part_of_vertex[v] = t.part_of_vertex(v);
  gl.parts = GlBuffer::make();
  glBindBuffer(GL_ARRAY_BUFFER, gl.parts);
  glBufferData(GL_ARRAY_BUFFER, part_of_vertex.size() * sizeof(std::uint32_t), part_of_vertex.data(),
               GL_STATIC_DRAW);
  glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, 0, nullptr);
  glEnableVertexAttribArray(2);
  gl.indices = GlBuffer::make();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, t.triangles.size() * sizeof(glm::uvec3), t.triangles.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  vertex_reach_ = ScreenTiles::longest_edges(t.positions, t.triangles);
  closed_ = is_closed_and_outward(t);

  gl.maps = GlTexture::make();
  gl.layer_of_part = GlBuffer::make();
  gl.layer_of_part_texture = GlTexture::make();
  style_of_part_.assign(t.parts.size(), 0);
  GLint max_samples = 4;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ =
      std::clamp(max_samples, 1, std::getenv("AIRBRUSH_MSAA") ? std::atoi(std::getenv("AIRBRUSH_MSAA")) : 4);
}

Renderer::~Renderer() = default;  // the handles delete their GL objects

const std::vector<Stroke>& Renderer::view_strokes() const {
  static const std::vector<Stroke> none;
  return stroke_pass_ ? stroke_pass_->strokes() : none;
}

void Renderer::set_map(const SphereMap& map) {
  set_maps({&map}, {});
}

void Renderer::set_maps(const std::vector<const SphereMap*>& maps,
                        const std::vector<std::uint32_t>& map_of_part,
                        const std::vector<SurfaceColor::Source>& color_of_map) {
  if (maps.empty() || maps.size() > kMaxMaps)
    throw Error("part maps", "a figure is shaded by 1 to " + std::to_string(kMaxMaps) +
                                 " distinct maps, not " + std::to_string(maps.size()));
  const auto per_pixel = [&](std::size_t i) {
    return i < color_of_map.size() && color_of_map[i] != SurfaceColor::Source::none;
  };
  int size = 0, layers = 0;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    size = std::max(size, maps[i]->size());
    // A map drawn as it is needs its first layer only.
    layers += per_pixel(i) ? static_cast<int>(maps[i]->layer_count()) : 1;
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, gl_->maps);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA16F, size, size, layers, 0, GL_RGBA, GL_FLOAT, nullptr);
  layer_parameterizations_.assign(kMaxMaps, 0);
  int next = 0;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const SphereMap& m = *maps[i];
    const SphereMap resized = m.size() == size ? SphereMap{} : resample(m, m.parameterization, size);
    const SphereMap& map = m.size() == size ? m : resized;
    map_base_[i] = next;
    map_layout_[i] = static_cast<int>(map.layers());
    map_per_pixel_[i] = per_pixel(i);
    map_mean_[i] = mean_color(SphereMap{map.image, map.parameterization});
    map_mean_lab_[i] = linear_to_oklab(map_mean_[i]);
    for (std::size_t l = 0; l < (per_pixel(i) ? map.layer_count() : 1); ++l)
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, next++, size, size, 1, GL_RGBA, GL_FLOAT,
                      map.layer(l).pixels.data());
    layer_parameterizations_[i] = static_cast<int>(m.parameterization);
  }
  map_size_ = size;
  maps_have_mips_ = false;
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  per_part_maps_ = maps.size() > 1;
  map_count_ = static_cast<int>(maps.size());
  std::vector<std::uint32_t> layers_of_part(topology().parts.size(), 0);
  for (std::size_t p = 0; p < layers_of_part.size() && p < map_of_part.size(); ++p)
    layers_of_part[p] = map_of_part[p] < maps.size() ? map_of_part[p] : 0;
  // The mesh's own colors, drawn where a part's map takes them.
  std::vector<SurfaceColor::Source> sources(layers_of_part.size(), SurfaceColor::Source::none);
  for (std::size_t p = 0; p < sources.size(); ++p)
    if (per_pixel(layers_of_part[p])) sources[p] = color_of_map[layers_of_part[p]];
  per_pixel_colors_ = std::any_of(sources.begin(), sources.end(),
                                  [](SurfaceColor::Source s) { return s != SurfaceColor::Source::none; });
  if (!per_pixel_colors_) {
    gl_->surface_colors.reset();
  } else if (!gl_->surface_colors || sources != surface_sources_) {
    gl_->surface_colors = std::make_unique<SurfaceColorBuffers>(topology(), sources, mesh_->name());
  }
  surface_sources_ = std::move(sources);
  if (!per_part_maps_) return;
  glBindBuffer(GL_TEXTURE_BUFFER, gl_->layer_of_part);
  glBufferData(GL_TEXTURE_BUFFER, layers_of_part.size() * sizeof(std::uint32_t), layers_of_part.data(),
               GL_STATIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, gl_->layer_of_part_texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_R32UI, gl_->layer_of_part);
}

void Renderer::set_style(const DrawStyle& style) {
  set_styles({style}, {});
}

void Renderer::set_styles(std::vector<DrawStyle> styles, std::vector<std::uint32_t> style_of_part) {
  if (styles.empty()) throw Error("renderer", "no style to draw with", Error::Kind::internal);
  style_of_part.resize(topology().parts.size(), 0);
  for (std::uint32_t& s : style_of_part)
    if (s >= styles.size()) s = 0;
  styles_ = std::move(styles);
  style_of_part_ = std::move(style_of_part);
}

namespace {

// Throws if the bound framebuffer is incomplete.
void check_framebuffer(const char* name) {
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL", std::string("the ") + name + " framebuffer is incomplete", Error::Kind::internal);
}

// (Re)allocates `texture` as a width x height image of `format` and makes it `attachment` of `fbo`, alone.
void attach_new_texture(GLuint fbo, GLenum attachment, GLuint texture, GLenum format, int width, int height,
                        GLint filter, const char* name) {
  const bool depth = attachment == GL_DEPTH_STENCIL_ATTACHMENT;
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, format, width, height, 0, depth ? GL_DEPTH_STENCIL : GL_RGBA,
               depth ? GL_UNSIGNED_INT_24_8 : GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, texture, 0);
  if (depth) glDrawBuffer(GL_NONE), glReadBuffer(GL_NONE);
  check_framebuffer(name);
}

}  // namespace

void Renderer::ensure_framebuffers(int width, int height) {
  if (width == fb_width_ && height == fb_height_ && gl_->msaa_fbo) return;
  // What this context can make, asked before allocating anything (the CLI's own limit is lower still).
  GLint max_texture = 0, max_renderbuffer = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_renderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  const GLint max_side = std::min({max_texture, max_renderbuffer, max_viewport[0], max_viewport[1]});
  if (width < 1 || height < 1 || width > max_side || height > max_side)
    throw Error("render size", std::to_string(width) + "x" + std::to_string(height) +
                                   " is more than this OpenGL can make (" + std::to_string(max_side) +
                                   " a side)");
  if (!gl_->msaa_fbo) {
    gl_->msaa_fbo = GlFramebuffer::make();
    gl_->resolve_fbo = GlFramebuffer::make();
    gl_->msaa_color = GlTexture::make();
    gl_->msaa_depth = GlTexture::make();
    gl_->eye_depth = GlTexture::make();
    gl_->resolve_color = GlTexture::make();
    gl_->depth_fbo = GlFramebuffer::make();
    gl_->depth_texture = GlTexture::make();
    gl_->normals_fbo = GlFramebuffer::make();
    gl_->normals_texture = GlTexture::make();
  }
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_color);
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA16F, width, height, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_depth);
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_DEPTH24_STENCIL8, width, height, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_color, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE,
                         gl_->msaa_depth, 0);
  // The part buffer, if any, is made again at the new size when a frame next needs it.
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, 0);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D_MULTISAMPLE, 0, 0);
  part_fb_width_ = part_fb_height_ = 0;
  surface_color_width_ = surface_color_height_ = 0;
  check_framebuffer("multisampled");
  attach_new_texture(gl_->resolve_fbo, GL_COLOR_ATTACHMENT0, gl_->resolve_color, GL_RGBA16F, width, height,
                     GL_LINEAR, "resolve");
  glBindTexture(GL_TEXTURE_2D, gl_->eye_depth);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, gl_->eye_depth, 0);
  check_framebuffer("resolve with eye depth");
  attach_new_texture(gl_->depth_fbo, GL_DEPTH_STENCIL_ATTACHMENT, gl_->depth_texture, GL_DEPTH24_STENCIL8,
                     width, height, GL_NEAREST, "depth");
  attach_new_texture(gl_->normals_fbo, GL_COLOR_ATTACHMENT0, gl_->normals_texture, GL_RGBA16F, width, height,
                     GL_NEAREST, "normals");
  fb_width_ = width;
  fb_height_ = height;
}

void Renderer::ensure_part_buffers(int width, int height) {
  if (width == part_fb_width_ && height == part_fb_height_ && gl_->msaa_parts) return;
  if (!gl_->msaa_parts) {
    gl_->msaa_parts = GlRenderbuffer::make();
    gl_->parts_fbo = GlFramebuffer::make();
    gl_->parts_texture = GlTexture::make();
  }
  glBindRenderbuffer(GL_RENDERBUFFER, gl_->msaa_parts);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_R32UI, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, gl_->msaa_parts);
  check_framebuffer("multisampled parts");
  glBindTexture(GL_TEXTURE_2D, gl_->parts_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32UI, width, height, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->parts_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, gl_->parts_texture, 0);
  check_framebuffer("parts");
  part_fb_width_ = width, part_fb_height_ = height;
}

void Renderer::ensure_surface_color_buffer(int width, int height) {
  if (width == surface_color_width_ && height == surface_color_height_ && gl_->msaa_surface_colors) return;
  if (!gl_->msaa_surface_colors) gl_->msaa_surface_colors = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_surface_colors);
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA16F, width, height, GL_TRUE);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_TEXTURE_2D_MULTISAMPLE,
                         gl_->msaa_surface_colors, 0);
  check_framebuffer("multisampled surface colors");
  surface_color_width_ = width, surface_color_height_ = height;
}

std::vector<std::uint32_t> Renderer::part_ids() const {
  if (!last_frame_had_ids_) return {};
  const int w = part_fb_width_, h = part_fb_height_;
  std::vector<std::uint32_t> bottom_up(std::size_t(w) * h), out(bottom_up.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->parts_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_INT, bottom_up.data());
  for (int y = 0; y < h; ++y)
    std::copy_n(&bottom_up[std::size_t(h - 1 - y) * w], w, &out[std::size_t(y) * w]);
  return out;
}

glm::vec4 Renderer::premultiplied_background() const {
  // The framebuffers hold premultiplied color, so a transparent background composites correctly.
  return glm::vec4(style().background.value_or(glm::vec3(0.0f)), style().background ? 1.0f : 0.0f);
}

void Renderer::draw_frame(const FrameSettings& frame) {
  const Camera& cam = frame.camera;
  if (cam.width < 1 || cam.height < 1 || static_cast<long long>(cam.width) * cam.height > kMaxRenderPixels)
    throw Error("render size", std::to_string(cam.width) + "x" + std::to_string(cam.height) + ": at most " +
                                   std::to_string(kMaxRenderPixels / 1000000) + " megapixels");
  const int w = cam.width, h = cam.height;
  ensure_framebuffers(w, h);
  const glm::vec4 background = premultiplied_background();
  stats_ = {};
  gl_->timer.start(frame.profile, stats_);
  gl_->drawn = glm::ivec4(0);

  // The surface, multisampled: for the full look its normals (and coverage), for the bare floor its color.
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
  glViewport(0, 0, w, h);
  const glm::vec4 clear = frame.bare ? background : glm::vec4(0.0f);
  glClearColor(clear.x, clear.y, clear.z, clear.w);
  glClearStencil(0);
  glDepthMask(GL_TRUE);
  glStencilMask(0xFF);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  gl_->timer.end("clear");
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_STENCIL_TEST);
  const bool ids = keeps_part_ids(frame) && !frame.bare;
  if (ids) {
    ensure_part_buffers(w, h);
    const bool colors = per_pixel_colors_;
    if (colors) ensure_surface_color_buffer(w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, gl_->msaa_fbo);
    const GLenum all[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glDrawBuffers(colors ? 3 : 2, all);
    const GLuint none[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 1, none);
    const GLfloat transparent[4] = {0, 0, 0, 0};
    if (colors) glClearBufferfv(GL_COLOR, 2, transparent);
  }
  if (!frame.bare && topology().face_count() > kDenseFaces) {  // on side threads: see kDenseFaces
    start_finding_shade_tiles(frame);
    if (draws_strokes(frame)) stroke_pass().start_search(mesh_, frame, styles_, style_of_part_);
  }
  draw_surface(frame, ids);
  gl_->timer.end("surface");
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->msaa_fbo);
  last_frame_had_ids_ = ids;
  if (ids) {  // one sample's part per pixel (an integer buffer resolves to one of its samples)
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->parts_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    gl_->timer.end("resolve parts");
  }
  if (frame.bare) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->resolve_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_->drawn = {0, 0, w, h};  // the floor reads all of it back
    gl_->timer.end("resolve color");
    return;
  }
  // Resolve the depth for the edge methods' hidden lines (the strokes' comes from the shade pass, the
  // depth cue reads the samples). The normals are not resolved: the shade pass averages each pixel's
  // samples itself, which on llvmpipe saves a full-screen copy (17 ms at 1920x1080).
  if (draws_edge_lines(frame)) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->depth_fbo);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    gl_->timer.end("resolve depth");
  }
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_fbo);
  glDisable(GL_DEPTH_TEST);  // from here on the lines test visibility in their shaders
  shade_surface(frame, background);
  gl_->timer.end("shade");

  if (stroke_pass_ && !draws_strokes(frame)) stroke_pass_->clear();
  if (frame.lines) draw_lines(frame);
  if (draws_edge_lines(frame)) {
    gl_->drawn = {0, 0, w, h};  // their lines may be anywhere
    gl_->timer.end("lines");
  }
  glEnable(GL_DEPTH_TEST);
}

StrokePass& Renderer::stroke_pass() {
  std::unique_ptr<LinePass>& pass = line_passes_[static_cast<std::size_t>(LineMethod::strokes)];
  if (!pass) {
    auto strokes = std::make_unique<StrokePass>(*gl_);
    stroke_pass_ = strokes.get();
    pass = std::move(strokes);
  }
  return *stroke_pass_;
}

void Renderer::draw_lines(const FrameSettings& frame) {
  std::unique_ptr<LinePass>& pass = line_passes_[static_cast<std::size_t>(frame.method)];
  if (frame.method == LineMethod::strokes) stroke_pass();
  if (!pass) pass = make_edge_line_pass(frame.method, *gl_);
  const Camera& cam = frame.camera;
  const LineFrame f{frame,
                    style(),
                    styles_,
                    style_of_part_,
                    cam.projection * cam.view,
                    cam.eye_to_mesh(frame.light_eye),
                    stats_,
                    last_frame_had_ids_};
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  pass->draw(*mesh_, f);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

void Renderer::draw_surface(const FrameSettings& frame, bool ids) {
  const Camera& cam = frame.camera;
  const bool colors = per_pixel_colors_ && ids && gl_->surface_colors;
  const GlProgram& program = frame.bare ? gl_->bare.get(kNoSurfaceExtras)
                                        : gl_->surface.get(std::string("#define PARTS ") + (ids ? "1" : "0") +
                                                           "\n#define COLORS " + (colors ? "1" : "0") + "\n");
  program.use();
  const glm::mat3 normal_matrix = glm::inverseTranspose(glm::mat3(cam.view));
  glUniformMatrix4fv(program.uniform("u_model_view"), 1, GL_FALSE, glm::value_ptr(cam.view));
  glUniformMatrix4fv(program.uniform("u_projection"), 1, GL_FALSE, glm::value_ptr(cam.projection));
  glUniformMatrix3fv(program.uniform("u_normal_matrix"), 1, GL_FALSE, glm::value_ptr(normal_matrix));
  if (frame.bare) {
    glUniform3f(program.uniform("u_color"), 0.7f, 0.6f, 0.55f);
  } else {
    // Push the surface back a little so the lines drawn on it pass the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);
  }
  if (!frame.surface) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  // A closed, outward surface seen from outside (all of it beyond the near plane): its back faces are all
  // hidden behind its front faces, and culling them spares llvmpipe their setup (the dragon's surface pass
  // 310 -> 200 ms). Any other surface draws its back faces, an open mesh's inside.
  const float view_scale = glm::length(glm::vec3(cam.view[0]));
  const float centre_depth = -(cam.view * glm::vec4(bounds().center, 1.0f)).z;
  if (closed_ && centre_depth - bounds().radius * view_scale > cam.near_plane) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  }
  // The surface's own color where its vertex array has none: white, no texture.
  glVertexAttrib4f(3, 1.0f, 1.0f, 1.0f, 1.0f);
  glVertexAttrib3f(4, 0.0f, 0.0f, -1.0f);
  if (colors && !frame.bare) {
    gl_->surface_colors->draw(program);
  } else {
    glBindVertexArray(gl_->mesh_vao);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * topology().face_count()), GL_UNSIGNED_INT, nullptr);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
}

Image Renderer::render(const FrameSettings& frame) {
  Image out;
  render_into(frame, out);
  return out;
}

void Renderer::render_into(const FrameSettings& frame, Image& out) {
  draw_frame(frame);
  const int w = frame.camera.width, h = frame.camera.height;
  // Only what was drawn (grown by the blur's reach) is read back; the rest of the frame is its background.
  const bool blur = frame.blur && !frame.bare && style().blur_pixels > 0.0f;
  const int reach = blur ? gaussian_radius(style().blur_pixels) : 0;
  glm::ivec4 region =
      gl_->drawn.z > gl_->drawn.x ? gl_->drawn + glm::ivec4(-reach, -reach, reach, reach) : glm::ivec4(0);
  region = glm::clamp(region, glm::ivec4(0), glm::ivec4(w, h, w, h));
  const glm::vec4 background = premultiplied_background();
  Image& raw = readback_;  // kept between frames: fresh pages cost more than the copy on some machines
  raw.width = w, raw.height = h;
  raw.pixels.resize(std::size_t(w) * h);
  if (region.z > region.x && region.w > region.y) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolve_fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, w);
    glReadPixels(region.x, region.y, region.z - region.x, region.w - region.y, GL_RGBA, GL_FLOAT,
                 raw.pixels.data() + std::size_t(region.y) * w + region.x);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }
  gl_->timer.end("read back");
  // GL's color is premultiplied, as the blur wants it; its rows run bottom-up. Only around what was drawn:
  // beyond it the frame is its background, which the blur leaves as it is. Each row is blurred,
  // un-premultiplied and flipped into `out` in one go (blurred in place, then converted, it went through
  // memory three times: 8 ms of the dragon's frame rather than 3).
  out.width = w, out.height = h;
  out.pixels.resize(std::size_t(w) * h);
  const auto straight =
      [](const glm::vec4& p) {  // by the reciprocal: three divisions cost a fifth of the pass
        if (!(p.w > 0.0f)) return glm::vec4(0.0f);
        glm::vec4 q;
        store4(q, load4(p) * (1.0f / p.w));
        q.w = p.w;
        return q;
      };
  const glm::vec4 outside = straight(background);
  const auto write_row = [&](int row, const glm::vec4* src) {  // GL's row `row`, from region.x
    glm::vec4* dst = &out.pixels[std::size_t(h - 1 - row) * w];
    std::fill(dst, dst + region.x, outside);
    for (int x = region.x; x < region.z; ++x) dst[x] = straight(src[x - region.x]);
    std::fill(dst + region.z, dst + w, outside);
  };
  parallel_for(0, h, [&](int row) {
    if (row < region.y || row >= region.w) std::fill_n(&out.pixels[std::size_t(h - 1 - row) * w], w, outside);
  });
  const float sigma = blur ? style().blur_pixels : 0.0f;
  gaussian_blur_premultiplied_rows(raw, sigma, region, write_row);
  gl_->timer.end(blur ? "blur, un-premultiply, flip" : "un-premultiply, flip");
}

void Renderer::render_to(const FrameSettings& frame, GLuint target, int x, int y,
                         const glm::vec3& background) {
  draw_frame(frame);
  const int w = frame.camera.width, h = frame.camera.height;
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(x, y, w, h);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  gl_->present.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, gl_->resolve_color);
  glUniform1i(gl_->present.uniform("u_frame"), 0);
  glUniform3f(gl_->present.uniform("u_background"), background.x, background.y, background.z);
  gl_->draw_full_screen();
}

}  // namespace airbrush
