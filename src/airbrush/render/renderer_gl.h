// Renderer::Gl: the renderer's OpenGL objects (programs, buffers, textures, framebuffers), every one an
// owning handle. Internal to the renderer's sources, so that renderer.h includes no GL header.
#pragma once

#include "airbrush/render/gl_program.h"
#include "airbrush/render/renderer.h"

namespace airbrush {

struct Renderer::Gl {
  GlProgram surface_, bare_, shade_, composite_, lines_, gpu_lines_, stencil_, present_, stroke_program_,
      stroke_composite_;
  GlVertexArray present_vao_;
  GlVertexArray vao_;
  GlBuffer positions_, normals_, indices_;
  GlVertexArray adjacency_vao_;
  GlBuffer adjacency_indices_;
  GlVertexArray line_vao_;
  GlBuffer line_endpoints_;
  GlTexture line_endpoints_texture_;
  GlVertexArray stroke_vao_;
  GlBuffer stroke_vertices_;
  GlTexture map_texture_;
  GlFramebuffer msaa_fbo_, resolve_fbo_;
  GlRenderbuffer msaa_color_, msaa_depth_;
  GlTexture resolve_color_;
  GlFramebuffer depth_fbo_;  ///< the surface's depth, resolved, for hidden-line removal
  GlTexture depth_texture_;
  /// The surface's normals, averaged over each pixel's samples (later, the stencil method's resolved lines).
  GlFramebuffer normals_fbo_;
  GlTexture normals_texture_;
};

}  // namespace airbrush
