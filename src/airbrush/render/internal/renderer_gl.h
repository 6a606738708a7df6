// RendererGl: the OpenGL objects of a Renderer's surface and frame (the mesh's buffers, the map, the
// framebuffers and the programs of the passes that every frame runs), every one an owning handle; the line
// methods keep their own (line_passes.h). Internal to the renderer's sources, so that renderer.h includes no
// GL header.
#pragma once

#include <memory>

#include "airbrush/render/internal/gl_program.h"
#include "airbrush/render/internal/pass_timer.h"
#include "airbrush/render/internal/screen_tiles.h"
#include "airbrush/render/internal/surface_colors.h"
#include "airbrush/render/internal/tile_quads.h"

namespace airbrush {

struct RendererGl {
  GlProgram present;
  /// surface_fs (bare_fs for the floor), with the part and color outputs where a frame draws them
  GlProgramVariants surface, bare;
  GlProgramVariants shade;    ///< shade_fs, compiled for the features a frame uses (Renderer::shade_defines)
  GlVertexArray present_vao;  ///< no attributes: one triangle over the viewport (present_vs)
  GlVertexArray mesh_vao;     ///< positions (0), normals (1) and parts (2), indexed by `indices`
  GlBuffer positions, normals, parts, indices;
  GlTexture maps;  ///< a 2-D array texture: the figure's distinct maps' layers, each map's in a run
  /// Where a map colors by the mesh's own colors: the mesh corner by corner with them, and the samples'
  /// colors drawn beside the normals (made when a look first asks for them).
  std::unique_ptr<SurfaceColorBuffers> surface_colors;
  GlTexture msaa_surface_colors;
  /// The part of each pixel (part + 1, 0: none): drawn into msaa_parts beside the normals when asked for
  /// (a figure whose parts have maps of their own, or picking), resolved into parts_texture.
  GlRenderbuffer msaa_parts;
  GlFramebuffer parts_fbo;
  GlTexture parts_texture;
  GlBuffer layer_of_part;  ///< per part, its map's layer (a buffer texture of R32UI)
  GlTexture layer_of_part_texture;
  GlFramebuffer msaa_fbo, resolve_fbo;
  GlTexture msaa_color;  ///< multisampled: the shade pass reads its samples itself (no resolve pass)
  GlTexture msaa_depth;  ///< multisampled depth and stencil: the shade pass reads its first samples
  GlTexture resolve_color;
  /// Beside resolve_color: each pixel's eye-space distance (R32F, +infinity where no surface), drawn by the
  /// shade pass where the strokes read it (their visibility), which costs less than resolving the depth.
  GlTexture eye_depth;
  GlFramebuffer depth_fbo;  ///< the surface's depth, resolved, for the edge methods' hidden-line removal
  GlTexture depth_texture;
  /// A scratch layer for the edge line methods (the stencil method's resolved lines). The strokes keep a
  /// layer of their own (StrokePass), which must stay zero between frames.
  GlFramebuffer normals_fbo;
  GlTexture normals_texture;

  /// Times the frame's passes where it is profiled (the line passes' too, hence mutable).
  mutable PassTimer timer;
  /// The full-screen passes' rectangles (the shade pass's and the strokes' layers'), drawn by tile_quads.
  ScreenTiles shade_tiles;
  mutable TileQuads tile_quads;
  /// The bounding rectangle (window pixels x0, y0, x1, y1) of what this frame drew over its background, so
  /// far: the blur need not go beyond it.
  mutable glm::ivec4 drawn{0};
  void add_drawn(const std::vector<glm::ivec4>& rectangles) const {
    for (const glm::ivec4& r : rectangles)
      drawn = drawn.z <= drawn.x ? r
                                 : glm::ivec4(glm::min(glm::ivec2(drawn), glm::ivec2(r)),
                                              glm::max(glm::ivec2(drawn.z, drawn.w), glm::ivec2(r.z, r.w)));
  }

  /// One triangle covering the viewport, for the full-screen passes (their vertex shader is present_vs).
  void draw_full_screen() const {
    glBindVertexArray(present_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }
};

}  // namespace airbrush
