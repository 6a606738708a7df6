// Whether a mesh's back faces can be skipped: a surface that is closed (every edge shared by two faces),
// consistently wound and turned outwards is first met, along any ray from outside it, on a front face, so
// from a viewpoint outside it the back faces are always hidden and a renderer may cull them.
#pragma once

#include "airbrush/geometry/topology.h"

namespace airbrush {

/// True when every edge of `t` is manifold and walked in opposite directions by its two faces, and every
/// component encloses a positive volume (its faces counter-clockwise seen from outside).
bool is_closed_and_outward(const MeshTopology& t);

}  // namespace airbrush
