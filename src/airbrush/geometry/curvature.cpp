#include "airbrush/geometry/curvature.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "airbrush/core/parallel.h"

namespace airbrush {
namespace {

using glm::vec3;

// A symmetric 2x2 tensor [[a, b], [b, c]] in some tangent frame.
struct Tensor2 {
  float a = 0, b = 0, c = 0;
};

// Solves the symmetric positive (semi)definite N x N system m x = r by Cholesky-like elimination; returns
// false when it is singular.
template <int N>
bool solve(std::array<std::array<double, N>, N> m, std::array<double, N> r, std::array<double, N>& x) {
  for (int i = 0; i < N; ++i) {
    int pivot = i;
    for (int k = i + 1; k < N; ++k)
      if (std::abs(m[k][i]) > std::abs(m[pivot][i])) pivot = k;
    if (!(std::abs(m[pivot][i]) > 1e-30)) return false;
    std::swap(m[i], m[pivot]);
    std::swap(r[i], r[pivot]);
    for (int k = i + 1; k < N; ++k) {
      const double f = m[k][i] / m[i][i];
      for (int j = i; j < N; ++j) m[k][j] -= f * m[i][j];
      r[k] -= f * r[i];
    }
  }
  for (int i = N - 1; i >= 0; --i) {
    double s = r[i];
    for (int j = i + 1; j < N; ++j) s -= m[i][j] * x[j];
    x[i] = s / m[i][i];
  }
  return true;
}

// Rotates the tangent frame (u, v) about the axis between its normal and `normal` so that it becomes
// tangent to `normal` (the smallest rotation).
void rotate_frame(vec3& u, vec3& v, const vec3& normal) {
  const vec3 old_normal = glm::cross(u, v);
  const float d = glm::dot(old_normal, normal);
  if (d <= -0.9999f) {  // opposite: flip
    u = -u, v = -v;
    return;
  }
  // Rodrigues: rotate by the angle between old_normal and normal about their cross product.
  const vec3 axis = glm::cross(old_normal, normal);
  const float s = glm::length(axis);
  if (s < 1e-7f) return;
  const vec3 k = axis / s;
  auto rot = [&](const vec3& x) { return x * d + glm::cross(k, x) * s + k * glm::dot(k, x) * (1.0f - d); };
  u = rot(u), v = rot(v);
}

// The tensor `t` of frame (fu, fv) expressed in the frame (u, v), which lies in the same plane.
Tensor2 reframe(const Tensor2& t, const vec3& fu, const vec3& fv, const vec3& u, const vec3& v) {
  const float u1 = glm::dot(u, fu), v1 = glm::dot(u, fv), u2 = glm::dot(v, fu), v2 = glm::dot(v, fv);
  return {t.a * u1 * u1 + 2.0f * t.b * u1 * v1 + t.c * v1 * v1,
          t.a * u1 * u2 + t.b * (u1 * v2 + v1 * u2) + t.c * v1 * v2,
          t.a * u2 * u2 + 2.0f * t.b * u2 * v2 + t.c * v2 * v2};
}

// The third-order tensor `c` (C111, C112, C122, C222) of frame (fu, fv) in the coplanar frame (u, v).
glm::vec4 reframe3(const glm::vec4& c, const vec3& fu, const vec3& fv, const vec3& u, const vec3& v) {
  const float u1 = glm::dot(u, fu), v1 = glm::dot(u, fv), u2 = glm::dot(v, fu), v2 = glm::dot(v, fv);
  const float a = c.x, b = c.y, cc = c.z, d = c.w;
  return {a * u1 * u1 * u1 + 3.0f * b * u1 * u1 * v1 + 3.0f * cc * u1 * v1 * v1 + d * v1 * v1 * v1,
          a * u1 * u1 * u2 + b * (u1 * u1 * v2 + 2.0f * u1 * v1 * u2) +
              cc * (u2 * v1 * v1 + 2.0f * u1 * v1 * v2) + d * v1 * v1 * v2,
          a * u1 * u2 * u2 + b * (v1 * u2 * u2 + 2.0f * u1 * u2 * v2) +
              cc * (u1 * v2 * v2 + 2.0f * u2 * v1 * v2) + d * v1 * v2 * v2,
          a * u2 * u2 * u2 + 3.0f * b * u2 * u2 * v2 + 3.0f * cc * u2 * v2 * v2 + d * v2 * v2 * v2};
}

// The Voronoi share of each corner of the triangle in its area (Meyer et al. 2003's mixed areas).
glm::vec3 corner_areas(const vec3& p0, const vec3& p1, const vec3& p2) {
  const vec3 e[3] = {p2 - p1, p0 - p2, p1 - p0};  // e[i] is opposite corner i
  const float area = 0.5f * glm::length(glm::cross(e[0], e[1]));
  if (!(area > 0.0f)) return glm::vec3(0.0f);
  const float l2[3] = {glm::dot(e[0], e[0]), glm::dot(e[1], e[1]), glm::dot(e[2], e[2])};
  // Barycentric weights of the circumcentre.
  const float w[3] = {l2[0] * (l2[1] + l2[2] - l2[0]), l2[1] * (l2[2] + l2[0] - l2[1]),
                      l2[2] * (l2[0] + l2[1] - l2[2])};
  if (w[0] <= 0.0f) return {0.5f * area, 0.25f * area, 0.25f * area};
  if (w[1] <= 0.0f) return {0.25f * area, 0.5f * area, 0.25f * area};
  if (w[2] <= 0.0f) return {0.25f * area, 0.25f * area, 0.5f * area};
  const float scale = 0.5f * area / (w[0] + w[1] + w[2]);
  return {scale * (w[1] + w[2]), scale * (w[2] + w[0]), scale * (w[0] + w[1])};
}

// A face's orthonormal frame: u along its first edge, v in its plane, (u x v) its normal.
struct FaceFrame {
  vec3 u, v, n;
  vec3 e[3];  ///< e[i] opposite corner i
};

FaceFrame face_frame(const MeshTopology& t, std::size_t f) {
  const glm::uvec3 tri = t.triangles[f];
  const vec3 p0 = t.positions[tri.x], p1 = t.positions[tri.y], p2 = t.positions[tri.z];
  FaceFrame ff;
  ff.e[0] = p2 - p1, ff.e[1] = p0 - p2, ff.e[2] = p1 - p0;
  ff.n = t.face_normals[f];
  const float len = glm::length(ff.e[0]);
  ff.u = len > 0.0f ? ff.e[0] / len : vec3(1, 0, 0);
  ff.v = glm::normalize(glm::cross(ff.n, ff.u));
  return ff;
}

// The face's second fundamental form in its frame, fitted to the change of the corners' normals along its
// edges (Rusinkiewicz 2004), or zero where the fit is singular.
Tensor2 second_fundamental_form(const MeshTopology& t, const glm::uvec3& tri, const FaceFrame& ff) {
  const vec3 n[3] = {t.vertex_normals[tri.x], t.vertex_normals[tri.y], t.vertex_normals[tri.z]};
  std::array<std::array<double, 3>, 3> m{};
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) {
    const vec3 dn = n[(i + 2) % 3] - n[(i + 1) % 3];  // along e[i], from corner i+1 to corner i+2
    const double eu = glm::dot(ff.e[i], ff.u), ev = glm::dot(ff.e[i], ff.v);
    const double nu = glm::dot(dn, ff.u), nvv = glm::dot(dn, ff.v);
    // a eu + b ev = nu; b eu + c ev = nv
    m[0][0] += eu * eu, m[0][1] += eu * ev, m[1][1] += ev * ev + eu * eu, m[1][2] += eu * ev,
        m[2][2] += ev * ev;
    r[0] += eu * nu, r[1] += ev * nu + eu * nvv, r[2] += ev * nvv;
  }
  m[1][0] = m[0][1], m[2][1] = m[1][2];
  std::array<double, 3> x{};
  Tensor2 ii;
  if (solve<3>(m, r, x)) ii = {float(x[0]), float(x[1]), float(x[2])};
  return ii;
}

// The derivative of the curvature tensor over the face (C111, C112, C122, C222 in its frame), fitted to the
// change of the vertices' principal tensors along its edges; zero where the fit is singular.
glm::vec4 curvature_derivative(const glm::uvec3& tri, const FaceFrame& ff, const MeshCurvature& out) {
  Tensor2 ii[3];  // each vertex's tensor in the face frame
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t vtx = tri[k];
    vec3 u = out.dir1[vtx], v = out.dir2[vtx];
    rotate_frame(u, v, ff.n);
    ii[k] = reframe(Tensor2{out.k1[vtx], 0.0f, out.k2[vtx]}, u, v, ff.u, ff.v);
  }
  std::array<std::array<double, 4>, 4> m{};
  std::array<double, 4> r{};
  for (int i = 0; i < 3; ++i) {
    const Tensor2 &from = ii[(i + 1) % 3], &to = ii[(i + 2) % 3];
    const double du = to.a - from.a, duv = to.b - from.b, dv = to.c - from.c;
    const double eu = glm::dot(ff.e[i], ff.u), ev = glm::dot(ff.e[i], ff.v);
    // C111 eu + C112 ev = du; C112 eu + C122 ev = duv; C122 eu + C222 ev = dv
    m[0][0] += eu * eu, m[0][1] += eu * ev;
    m[1][1] += ev * ev + eu * eu, m[1][2] += eu * ev;
    m[2][2] += ev * ev + eu * eu, m[2][3] += eu * ev;
    m[3][3] += ev * ev;
    r[0] += eu * du, r[1] += ev * du + eu * duv, r[2] += ev * duv + eu * dv, r[3] += ev * dv;
  }
  m[1][0] = m[0][1], m[2][1] = m[1][2], m[3][2] = m[2][3];
  std::array<double, 4> x{};
  glm::vec4 c(0.0f);
  if (solve<4>(m, r, x)) c = glm::vec4(float(x[0]), float(x[1]), float(x[2]), float(x[3]));
  return c;
}

// Vertex i's principal curvatures (k1 >= k2) and directions from its summed tensor `s` (weight, a, b, c in
// the frame fu, fv about normal n).
void principal_curvatures(const glm::vec4& s, const vec3& n, const vec3& fu, const vec3& fv,
                          MeshCurvature& out, std::size_t i) {
  const float a = s.y / s.x, b = s.z / s.x, c = s.w / s.x;
  const float mean = 0.5f * (a + c), h = std::sqrt(0.25f * (a - c) * (a - c) + b * b);
  out.k1[i] = mean + h, out.k2[i] = mean - h;
  // The eigenvector of the larger eigenvalue: (b, k1 - a) or (k1 - c, b).
  float x = b, y = out.k1[i] - a;
  if (std::abs(a - out.k1[i]) < std::abs(c - out.k1[i])) x = out.k1[i] - c, y = b;
  const float len = std::hypot(x, y);
  if (len > 1e-12f)
    x /= len, y /= len;
  else
    x = 1.0f, y = 0.0f;
  out.dir1[i] = glm::normalize(x * fu + y * fv);
  out.dir2[i] = glm::cross(n, out.dir1[i]);
}

}  // namespace

std::size_t MeshCurvature::memory_bytes() const {
  return (k1.size() + k2.size()) * sizeof(float) + (dir1.size() + dir2.size()) * sizeof(glm::vec3) +
         dcurv.size() * sizeof(glm::vec4);
}

MeshCurvature estimate_curvature(const MeshTopology& t) {
  const std::size_t nv = t.vertex_count(), nf = t.face_count();
  MeshCurvature out;
  out.k1.assign(nv, 0.0f), out.k2.assign(nv, 0.0f);
  out.dir1.resize(nv), out.dir2.resize(nv);
  out.dcurv.assign(nv, glm::vec4(0.0f));
  // Each vertex's starting frame: any tangent pair.
  std::vector<vec3> fu(nv), fv(nv);
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const vec3 n = t.vertex_normals[i];
      const vec3 a = std::abs(n.x) < 0.6f ? vec3(1, 0, 0) : vec3(0, 1, 0);
      fu[i] = glm::normalize(glm::cross(a, n));
      fv[i] = glm::cross(n, fu[i]);
    }
  });
  // Per face: the second fundamental form, and each corner's share of it in its vertex's frame.
  std::vector<glm::vec3> areas(nf);
  std::vector<std::array<glm::vec4, 3>> corner(nf);  // (weight, a, b, c) per corner
  parallel_for_ranges(std::size_t{0}, nf, 1 << 12, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const glm::uvec3 tri = t.triangles[f];
      const FaceFrame ff = face_frame(t, f);
      areas[f] = corner_areas(t.positions[tri.x], t.positions[tri.y], t.positions[tri.z]);
      const Tensor2 ii = second_fundamental_form(t, tri, ff);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t vtx = tri[k];
        vec3 u = fu[vtx], v = fv[vtx];
        rotate_frame(u, v, ff.n);
        const Tensor2 c = reframe(ii, ff.u, ff.v, u, v);
        corner[f][k] = glm::vec4(areas[f][k], c.a, c.b, c.c);
      }
    }
  });
  // Summed at the vertices (in face order, so the result does not depend on the threads).
  std::vector<glm::vec4> sum(nv, glm::vec4(0.0f));
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec4 c = corner[f][k];
      sum[t.triangles[f][k]] += glm::vec4(c.x, c.x * c.y, c.x * c.z, c.x * c.w);
    }
  // Diagonalized: k1 >= k2 and their directions.
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const glm::vec4 s = sum[i];
      const vec3 n = t.vertex_normals[i];
      if (!(s.x > 0.0f)) {
        out.dir1[i] = fu[i], out.dir2[i] = fv[i];
        continue;
      }
      principal_curvatures(s, n, fu[i], fv[i], out, i);
    }
  });

  // Per face: the derivative of the curvature tensor, fitted to the change of the vertices' tensors along
  // its edges, and each corner's share in its vertex's principal frame.
  std::vector<std::array<glm::vec4, 3>> dcorner(nf);
  parallel_for_ranges(std::size_t{0}, nf, 1 << 12, [&](std::size_t begin, std::size_t end) {
    for (std::size_t f = begin; f < end; ++f) {
      const glm::uvec3 tri = t.triangles[f];
      const FaceFrame ff = face_frame(t, f);
      const glm::vec4 c = curvature_derivative(tri, ff, out);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t vtx = tri[k];
        vec3 u = out.dir1[vtx], v = out.dir2[vtx];
        rotate_frame(u, v, ff.n);
        dcorner[f][k] = areas[f][k] * reframe3(c, ff.u, ff.v, u, v);
      }
    }
  });
  std::vector<glm::vec4> dsum(nv, glm::vec4(0.0f));
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) dsum[t.triangles[f][k]] += dcorner[f][k];
  parallel_for_ranges(std::size_t{0}, nv, 1 << 14, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (sum[i].x > 0.0f) out.dcurv[i] = dsum[i] / sum[i].x;
  });
  return out;
}

}  // namespace airbrush
