// SurfaceColorBuffers: what the surface pass needs to write each sample's own color (a part whose look's
// color is "vertex" or "texture"): the mesh drawn corner by corner (so texture seams stay seams), with each
// corner's color and texture coordinates, and the mesh's base color textures as layers of one array.
// Internal to the renderer.
#pragma once

#include <cstdint>
#include <vector>

#include "airbrush/geometry/topology.h"
#include "airbrush/render/internal/gl_program.h"
#include "airbrush/shading/map_color.h"

namespace airbrush {

class SurfaceColorBuffers {
 public:
  /// Builds the corner buffers for `t`, each part colored by its source (none: white; vertex: its vertex
  /// colors; texture: base color factor x texture x vertex colors, glTF's rule). The vertex array reads the
  /// given welded normals and parts per corner. Throws Error naming the mesh when a part asks for a color the
  /// mesh does not have (no vertex colors at all, or no texture or texture coordinates on any such part).
  SurfaceColorBuffers(const MeshTopology& t, const std::vector<SurfaceColor::Source>& source_of_part,
                      const std::string& mesh_name);

  /// Draws the mesh's triangles with the textures bound (the surface program in use).
  void draw(const GlProgram& program) const;
  std::size_t corner_count() const { return corners_; }

 private:
  GlVertexArray vao_;
  GlBuffer positions_, normals_, parts_, colors_, textures_;
  GlTexture texture_array_;
  std::size_t corners_ = 0;
};

}  // namespace airbrush
