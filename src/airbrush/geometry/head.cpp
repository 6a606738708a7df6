// The demo bust: a mannequin head and neck made of smoothly blended primitives, polygonised by polygonize().
//
// Units: the head is about 2.6 tall; y is up and the face looks down +z. Every feature is a signed distance
// primitive (or a close bound of one) blended with a polynomial smooth minimum, so the surface stays smooth
// enough for lit-sphere shading and its creases (lips, eyelids, ears, the neck cut) are where a portrait
// wants them.
#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "airbrush/geometry/polygonize.h"
#include "airbrush/geometry/procedural.h"

namespace airbrush {
namespace {

using glm::vec3;

float smooth_union(float a, float b, float k) {
  const float h = std::clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
  return glm::mix(b, a, h) - k * h * (1.0f - h);
}
float smooth_subtract(float a, float b, float k) {
  return -smooth_union(-a, b, k);
}

// A bound on the distance to an ellipsoid; exact for spheres, good enough near the surface otherwise.
float ellipsoid(const vec3& p, const vec3& c, const vec3& r) {
  const vec3 q = (p - c) / r;
  const float k0 = glm::length(q);
  const float k1 = glm::length(q / r);
  return k1 > 0.0f ? k0 * (k0 - 1.0f) / k1 : -std::min({r.x, r.y, r.z});
}

// A capsule whose radius runs from ra at a to rb at b.
float tapered_capsule(const vec3& p, const vec3& a, const vec3& b, float ra, float rb) {
  const vec3 ab = b - a;
  const float t = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab)) - glm::mix(ra, rb, t);
}

float head_field(vec3 p) {
  // The head is symmetric: model the right half and mirror.
  const vec3 m(std::abs(p.x), p.y, p.z);

  float d = ellipsoid(p, {0.0f, 0.28f, -0.08f}, {0.80f, 0.92f, 0.90f});                     // cranium
  d = smooth_union(d, ellipsoid(p, {0.0f, -0.28f, 0.16f}, {0.60f, 0.72f, 0.66f}), 0.30f);   // face and jaw
  d = smooth_union(d, ellipsoid(p, {0.0f, -0.86f, 0.42f}, {0.26f, 0.20f, 0.22f}), 0.22f);   // chin
  d = smooth_union(d, ellipsoid(m, {0.40f, -0.08f, 0.40f}, {0.24f, 0.18f, 0.24f}), 0.18f);  // cheekbones
  d = smooth_union(d, tapered_capsule(m, {0.05f, 0.26f, 0.70f}, {0.40f, 0.27f, 0.58f}, 0.10f, 0.08f),
                   0.12f);  // brow ridge

  // Shallow eye sockets, then closed lids: almond-shaped, as on a sculpted bust.
  d = smooth_subtract(d, ellipsoid(m, {0.29f, 0.10f, 0.82f}, {0.19f, 0.12f, 0.12f}), 0.12f);
  d = smooth_union(d, ellipsoid(m, {0.29f, 0.075f, 0.655f}, {0.15f, 0.075f, 0.13f}), 0.05f);

  // Nose: bridge to tip, wings either side.
  d = smooth_union(d, tapered_capsule(p, {0.0f, 0.16f, 0.76f}, {0.0f, -0.20f, 0.99f}, 0.055f, 0.085f), 0.10f);
  d = smooth_union(d, ellipsoid(m, {0.085f, -0.25f, 0.86f}, {0.075f, 0.06f, 0.07f}), 0.05f);

  // Lips, with the mouth line cut between them.
  d = smooth_union(d, ellipsoid(p, {0.0f, -0.46f, 0.80f}, {0.21f, 0.065f, 0.10f}), 0.06f);
  d = smooth_union(d, ellipsoid(p, {0.0f, -0.58f, 0.78f}, {0.18f, 0.07f, 0.10f}), 0.06f);
  d = smooth_subtract(d, ellipsoid(p, {0.0f, -0.515f, 0.88f}, {0.20f, 0.012f, 0.08f}), 0.02f);

  // Ears: flattened shells with a bowl pressed in.
  float ear = ellipsoid(m, {0.80f, 0.02f, -0.10f}, {0.10f, 0.27f, 0.17f});
  ear = smooth_subtract(ear, ellipsoid(m, {0.88f, 0.04f, -0.08f}, {0.05f, 0.17f, 0.10f}), 0.03f);
  d = smooth_union(d, ear, 0.05f);

  // Neck, cut flat at the bottom.
  const float neck_r = 0.40f;
  const float neck = std::max(glm::length(glm::vec2(p.x, (p.z + 0.10f) * 1.08f)) - neck_r, p.y - (-0.45f));
  d = smooth_union(d, neck, 0.28f);
  d = std::max(d, -1.45f - p.y);
  return d;
}

}  // namespace

Mesh make_head(int resolution) {
  resolution = std::max(resolution, 24);
  const Bounds box{{-1.10f, -1.55f, -1.10f}, {1.10f, 1.30f, 1.20f}};
  const float cell = (box.max.y - box.min.y) / static_cast<float>(resolution);
  Mesh mesh = polygonize(head_field, box, cell);
  relax_onto_surface(mesh, head_field, cell, 4);
  mesh.source = "builtin:head";
  return mesh;
}

}  // namespace airbrush
