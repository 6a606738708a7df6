// Procedural shapes, usable wherever a mesh path is, as `builtin:NAME[:RES]`.
//
//   builtin:sphere[:RES]  unit sphere at the origin; RES latitude bands (default 64), 2*RES longitude
//   segments builtin:cube          the cube [-1,1]^3, 12 triangles builtin:torus[:RES]   major radius 1,
//   minor radius 0.35, around the y axis; 2*RES by RES quads (default 32) builtin:head[:RES]    a smooth
//   mannequin head-and-neck bust facing +z, cut flat at the neck; RES is the
//                         polygonisation grid along the head's height (default 88, about 110k triangles)
#pragma once

#include <string>

#include "airbrush/geometry/mesh.h"

namespace airbrush {

/// Unit sphere: `bands` >= 2 latitude bands, 2*bands segments, single vertices at the poles.
Mesh make_sphere(int bands = 64);
/// The cube [-1,1]^3, 8 vertices and 12 outward-facing triangles.
Mesh make_cube();
/// Torus around the y axis: `segments` >= 3 around the ring, `sides` >= 3 around the tube.
Mesh make_torus(float major_radius = 1.0f, float minor_radius = 0.35f, int segments = 64, int sides = 32);
/// The demo bust: a closed, manifold, outward-oriented mannequin head and neck, about 2.6 units tall, the
/// face towards +z and the top of the head at +y. `resolution` (>= 24) grid cells span its height.
Mesh make_head(int resolution = 88);

/// Builds `builtin:NAME[:RES]`; throws Error naming the spec for an unknown name or a bad resolution.
Mesh make_builtin(const std::string& spec);

}  // namespace airbrush
