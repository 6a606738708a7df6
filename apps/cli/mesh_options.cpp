#include "mesh_options.h"

#include "airbrush/geometry/mesh_info.h"

namespace airbrush::cli {

std::string MeshOptions::key() const {
  std::string k;
  for (const std::string& m : meshes) k += m + '\n';
  return k + "parts=" + parts + "\nhide=" + hide + (keep_orientation ? "\n1" : "\n0");
}

void add_mesh_options(CLI::App& cmd, MeshOptions& o, bool default_mesh) {
  auto* meshes = cmd.add_option("mesh", o.meshes,
                                "Mesh files (OBJ, PLY, OFF, STL, glTF/GLB, optionally .gz) or builtin:NAME; "
                                "several make one figure, each file's parts under its name");
  if (default_mesh)
    meshes->capture_default_str();
  else
    meshes->required();
  cmd.add_option("--parts", o.parts,
                 "Keep only these parts: comma-separated shell globs matched against each part's name or "
                 "material (see 'airbrush info')");
  cmd.add_option("--hide", o.hide, "Drop these parts: comma-separated globs, as --parts");
  cmd.add_flag("--keep-orientation", o.keep_orientation, "Do not re-orient faces consistently");
}

std::shared_ptr<const MeshData> load_mesh(const MeshOptions& o) {
  return load_mesh_data(o.meshes, o.filter(), {o.keep_orientation});
}

std::shared_ptr<const MeshData> posed_mesh(const MeshAnimation& animation, double seconds,
                                           const MeshOptions& o) {
  return posed_mesh_data(animation, seconds, o.filter(), {o.keep_orientation}, mesh_name(o.meshes));
}

}  // namespace airbrush::cli
