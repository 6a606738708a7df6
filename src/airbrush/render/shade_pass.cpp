// The renderer's shade pass: the lit-sphere lookup once per pixel over the surface's multisampled normals
// (shade_fs.glsl), compiled for the features the frame uses.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "airbrush/render/internal/renderer_gl.h"
#include "airbrush/render/renderer.h"

namespace airbrush {

std::string Renderer::shade_defines(const FrameSettings& frame) const {
  // A map's parameterization and layout are compiled in where every map in use agrees (one map, most often),
  // so the orthographic lookup skips the equal-angle one's atan and a plain map the per-pixel colors' paths.
  const auto agreed = [&](const std::vector<int>& per_map, bool only_per_pixel) {
    int value = -1;
    for (int m = 0; m < map_count_; ++m) {
      if (only_per_pixel && !map_per_pixel_[static_cast<std::size_t>(m)]) continue;
      const int v = per_map[static_cast<std::size_t>(m)];
      if (value >= 0 && v != value) return -1;
      value = v;
    }
    return std::max(value, 0);
  };
  const bool per_pixel =
      std::any_of(map_per_pixel_.begin(), map_per_pixel_.begin() + map_count_, [](int p) { return p != 0; });
  const auto define = [](const char* name, int value) {
    return std::string("#define ") + name + " " + std::to_string(value) + "\n";
  };
  return define("SAMPLES", samples_) + define("PER_PART", per_part_maps_) + define("PER_PIXEL", per_pixel) +
         define("DEPTH_CUE", style().depth_cue.enabled()) +
         define("ORTHOGRAPHIC", frame.camera.orthographic) +
         define("PARAMETERIZATION", agreed(layer_parameterizations_, false)) +
         define("LAYERS", agreed(map_layout_, true)) + define("EYE_DEPTH", draws_strokes(frame));
}

std::vector<glm::ivec4> Renderer::find_shade_tiles(const Camera& cam, ScreenTiles& tiles) const {
  // A light mesh by its triangles' rectangles; a dense one (where that pass would cost milliseconds) by
  // balls about its vertices.
  tiles.reset(cam.width, cam.height);
  if (topology().face_count() <= kDenseFaces)
    tiles.mark_triangles(topology().positions, topology().triangles, cam.projection * cam.view);
  else
    tiles.mark_vertex_balls(topology().positions, vertex_reach_, cam);
  return tiles.rectangles();
}

void Renderer::start_finding_shade_tiles(const FrameSettings& frame) {
  // Only the renderer's mesh and vertex_reach_ are read, which outlive the task (shade_tiles_ is the
  // renderer's last member, so it waits for its threads first).
  shade_tiles_.start([this, cam = frame.camera] {
    ScreenTiles tiles;
    return find_shade_tiles(cam, tiles);
  });
}

void Renderer::shade_surface(const FrameSettings& frame, const glm::vec4& background) {
  const Camera& cam = frame.camera;
  // Outside the tiles that the surface's triangles touch there is only background: clear, and shade those
  // tiles alone (a figure covers a fifth of a portrait's frame; its bounding box's rectangle, three fifths).
  glClearColor(background.x, background.y, background.z, background.w);
  glClear(GL_COLOR_BUFFER_BIT);
  // Where the strokes read the depth, each pixel's eye distance beside its color (none: +infinity).
  const bool eye_depth = draws_strokes(frame);
  if (eye_depth) {
    const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, both);
    const GLfloat none[4] = {std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 1, none);
  }
  std::optional<std::vector<glm::ivec4>> found = shade_tiles_.take();
  if (!found) found = find_shade_tiles(cam, gl_->shade_tiles);  // not found in time (or not started): here
  const std::vector<glm::ivec4>& rectangles = *found;
  gl_->add_drawn(rectangles);
  if (rectangles.empty()) return glDrawBuffer(GL_COLOR_ATTACHMENT0);
  gl_->timer.end("shade: clear");  // the tiles were found during the surface pass
  const GlProgram& shade = gl_->shade.get(shade_defines(frame));
  shade.use();
  // Each sampler on a unit of its own (samplers of different types may not share one).
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_color);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, gl_->parts_texture);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_BUFFER, gl_->layer_of_part_texture);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, gl_->maps);
  glUniform1i(shade.uniform("u_normals"), 1);
  glUniform1i(shade.uniform("u_maps"), 0);
  glUniform1i(shade.uniform("u_parts"), 2);
  glUniform1i(shade.uniform("u_layer_of_part"), 3);
  set_shade_uniforms(frame, shade);
  const glm::mat4 inverse_projection = glm::inverse(cam.projection);
  glUniformMatrix4fv(shade.uniform("u_inverse_projection"), 1, GL_FALSE, glm::value_ptr(inverse_projection));
  glUniform2f(shade.uniform("u_viewport"), float(cam.width), float(cam.height));
  glUniform4f(shade.uniform("u_background"), background.x, background.y, background.z, background.w);
  gl_->tile_quads.draw(rectangles, cam.width, cam.height);
  glDrawBuffer(GL_COLOR_ATTACHMENT0);
}

void Renderer::set_shade_uniforms(const FrameSettings& frame, const GlProgram& shade) {
  const auto n = static_cast<GLsizei>(kMaxMaps);
  glUniform1iv(shade.uniform("u_parameterizations"), n, layer_parameterizations_.data());
  glUniform1iv(shade.uniform("u_map_base"), n, map_base_.data());
  glUniform1iv(shade.uniform("u_map_layers"), n, map_layout_.data());
  glUniform1iv(shade.uniform("u_map_per_pixel"), n, map_per_pixel_.data());
  glUniform3fv(shade.uniform("u_map_mean_lab"), n, glm::value_ptr(map_mean_lab_[0]));
  glUniform3fv(shade.uniform("u_map_mean"), n, glm::value_ptr(map_mean_[0]));
  glActiveTexture(GL_TEXTURE4);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, per_pixel_colors_ ? GLuint(gl_->msaa_surface_colors) : 0u);
  glUniform1i(shade.uniform("u_surface_colors"), 4);
  const DepthCue& cue = style().depth_cue;
  glActiveTexture(GL_TEXTURE6);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, gl_->msaa_depth);
  glUniform1i(shade.uniform("u_depth"), 6);
  glUniform2f(shade.uniform("u_near_far"), frame.camera.near_plane, frame.camera.far_plane);
  glActiveTexture(GL_TEXTURE0);
  if (!cue.enabled()) return;
  if (!maps_have_mips_) {  // the cue's softening reads blurrier levels of the maps
    glBindTexture(GL_TEXTURE_2D_ARRAY, gl_->maps);
    glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    maps_have_mips_ = true;
  }
  const Camera& cam = frame.camera;
  // Depths across the figure: its bounding sphere's front (0) to back (1), as eye distances.
  const float centre = -(cam.view * glm::vec4(bounds().center, 1.0f)).z;
  glUniform4f(shade.uniform("u_cue"), cue.strength, cue.near, cue.far,
              cue.by == DepthCue::By::focus ? cue.focus : -1.0f);
  glUniform2f(shade.uniform("u_cue_range"), centre - bounds().radius,
              std::max(2.0f * bounds().radius, 1e-6f));
  // Down to a map 8 texels across at full strength: the shading's large-scale tone only.
  glUniform1f(shade.uniform("u_cue_max_lod"), std::max(0.0f, std::log2(float(map_size_) / 8.0f)));
}

}  // namespace airbrush
