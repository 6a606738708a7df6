// A simplified stand-in for a dense mesh, drawn while the user drags (as Blender's viewport does), so that an
// interactive view stays responsive; the full mesh comes back when the drag ends.
#pragma once

#include <cstddef>

#include "airbrush/geometry/mesh.h"
#include "airbrush/geometry/topology.h"

namespace airbrush {

/// `topology`'s surface with about `target_faces` triangles (meshoptimizer's edge-collapse simplifier,
/// keeping the shape within a small error; where that cannot get near the target, as on noisy scans, its
/// sloppy vertex-clustering simplifier), its vertices compacted. A mesh already at or under the target
/// comes back as it is. The result has at least one triangle whenever the input has.
Mesh simplified_mesh(const MeshTopology& topology, std::size_t target_faces);

}  // namespace airbrush
