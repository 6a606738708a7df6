// The options that say which mesh a command works on, as `render`, `lines`, `info` and batch jobs take
// them: one or more mesh files (one figure: each file's parts under its stem), --parts and --hide globs,
// and --keep-orientation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "airbrush/geometry/mesh_animation.h"
#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/lines/mesh_data.h"

namespace airbrush::cli {

struct MeshOptions {
  std::vector<std::string> meshes{"builtin:head"};
  std::string parts, hide;  ///< comma-separated globs
  bool keep_orientation = false;

  /// What --parts and --hide ask for.
  PartFilter filter() const { return {split_globs(parts), split_globs(hide)}; }
  /// What tells two of these apart, for reusing a loaded mesh.
  std::string key() const;
};

/// Registers the positional meshes (at least one; `default_mesh`: builtin:head when none is given, else
/// required), --parts, --hide and --keep-orientation on `cmd`.
void add_mesh_options(CLI::App& cmd, MeshOptions& o, bool default_mesh = true);

/// The figure the options name, its parts chosen, its topology built. Throws Error: a glob that matches no
/// part names --parts or --hide.
std::shared_ptr<const MeshData> load_mesh(const MeshOptions& o);

/// The figure the options name (one glTF file) posed by its `animation` at `seconds`: load_mesh's figure with
/// its vertices moved (MeshAnimation::pose).
std::shared_ptr<const MeshData> posed_mesh(const MeshAnimation& animation, double seconds,
                                           const MeshOptions& o);

}  // namespace airbrush::cli
