#include "airbrush/shading/lit_sphere.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "airbrush/core/error.h"

namespace airbrush {
namespace {

glm::vec3 median_border_color(const Image& img) {
  std::vector<glm::vec3> border;
  for (int x = 0; x < img.width; ++x)
    border.push_back(img.at(x, 0)), border.push_back(img.at(x, img.height - 1));
  for (int y = 0; y < img.height; ++y)
    border.push_back(img.at(0, y)), border.push_back(img.at(img.width - 1, y));
  glm::vec3 m;
  for (int k = 0; k < 3; ++k) {
    std::vector<float> c(border.size());
    for (std::size_t i = 0; i < border.size(); ++i) c[i] = border[i][k];
    std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
    m[k] = c[c.size() / 2];
  }
  return m;
}

// The pixels unlike the background `bg`: further from it than the border's spread around it allows (at
// least 0.04 in linear). The median deviation, not a high percentile, since a sphere may touch the border
// over part of it.
std::vector<std::uint8_t> unlike_background(const Image& img, const glm::vec3& bg) {
  const int w = img.width, h = img.height;
  std::vector<float> dev;
  for (int x = 0; x < w; ++x) dev.push_back(glm::length(glm::vec3(img.at(x, 0)) - bg));
  for (int y = 0; y < h; ++y) dev.push_back(glm::length(glm::vec3(img.at(0, y)) - bg));
  std::nth_element(dev.begin(), dev.begin() + dev.size() / 2, dev.end());
  const float threshold = std::max(0.04f, 4.0f * dev[dev.size() / 2]);
  std::vector<std::uint8_t> fg(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec4 c = img.at(x, y);
      fg[std::size_t(y) * w + x] = c.w > 0.5f && glm::length(glm::vec3(c) - bg) > threshold;
    }
  return fg;
}

// The background: flooded from the border through pixels that are not foreground. What is not reached is
// foreground, so a highlight that happens to match the background stays part of the sphere.
std::vector<std::uint8_t> flood_from_border(const std::vector<std::uint8_t>& fg, int w, int h) {
  std::vector<std::uint8_t> outside(fg.size(), 0);
  std::vector<int> stack;
  auto push = [&](int x, int y) {
    const std::size_t i = std::size_t(y) * w + x;
    if (!fg[i] && !outside[i]) outside[i] = 1, stack.push_back(static_cast<int>(i));
  };
  for (int x = 0; x < w; ++x) push(x, 0), push(x, h - 1);
  for (int y = 0; y < h; ++y) push(0, y), push(w - 1, y);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int x = i % w, y = i / w;
    if (x > 0) push(x - 1, y);
    if (x + 1 < w) push(x + 1, y);
    if (y > 0) push(x, y - 1);
    if (y + 1 < h) push(x, y + 1);
  }
  return outside;
}

// The largest 4-connected blob of what is not `outside`: each pixel's blob id in `label` (-1 outside);
// returns the largest one's id and size (-1 and 0 for none).
std::pair<int, std::size_t> largest_blob(const std::vector<std::uint8_t>& outside, int w, int h,
                                         std::vector<int>& label) {
  label.assign(outside.size(), -1);
  int best = -1;
  std::size_t best_size = 0;
  std::vector<int> stack;
  for (std::size_t start = 0; start < outside.size(); ++start) {
    if (outside[start] || label[start] >= 0) continue;
    const int id = static_cast<int>(start);
    std::size_t size = 0;
    stack.assign(1, id);
    label[start] = id;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      ++size;
      const int x = i % w, y = i / w;
      const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= w || q[1] >= h) continue;
        const std::size_t j = std::size_t(q[1]) * w + q[0];
        if (!outside[j] && label[j] < 0) label[j] = id, stack.push_back(static_cast<int>(j));
      }
    }
    if (size > best_size) best_size = size, best = id;
  }
  return {best, best_size};
}

// The circle through the outline of blob `blob` (its pixels with a background 4-neighbour), fitted as
// x^2 + y^2 + D x + E y + F = 0 by least squares (Kasa).
Circle fit_outline(const std::vector<int>& label, int blob, const std::vector<std::uint8_t>& outside, int w,
                   int h, const std::string& where) {
  double sxx = 0, sxy = 0, syy = 0, sx = 0, sy = 0, n = 0, sxz = 0, syz = 0, sz = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      if (label[i] != blob) continue;
      const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1 || outside[i - 1] || outside[i + 1] ||
                        outside[i - w] || outside[i + w];
      if (!edge) continue;
      const double px = x + 0.5, py = y + 0.5, z = px * px + py * py;
      sxx += px * px, sxy += px * py, syy += py * py, sx += px, sy += py, n += 1;
      sxz += px * z, syz += py * z, sz += z;
    }
  // Normal equations for (D, E, F): [sxx sxy sx; sxy syy sy; sx sy n] (D E F) = -(sxz syz sz).
  const double a[3][3] = {{sxx, sxy, sx}, {sxy, syy, sy}, {sx, sy, n}};
  const double b[3] = {-sxz, -syz, -sz};
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (std::abs(det) < 1e-9) throw Error(where, "the sphere's outline is degenerate");
  auto solve = [&](int col) {
    double m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r][c] = c == col ? b[r] : a[r][c];
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
            m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) /
           det;
  };
  const double D = solve(0), E = solve(1), F = solve(2);
  const double r2 = D * D / 4 + E * E / 4 - F;
  if (r2 <= 0) throw Error(where, "the sphere's outline is degenerate");
  // Outline pixel centres lie half a pixel inside the true edge, on average.
  return Circle{static_cast<float>(-D / 2), static_cast<float>(-E / 2),
                static_cast<float>(std::sqrt(r2) + 0.5)};
}

}  // namespace

Circle find_disk(const Image& img, const std::string& where) {
  const int w = img.width, h = img.height;
  if (w < 8 || h < 8) throw Error(where, "image is too small to hold a painted sphere");
  const std::vector<std::uint8_t> outside =
      flood_from_border(unlike_background(img, median_border_color(img)), w, h);
  std::vector<int> label;
  const auto [blob, size] = largest_blob(outside, w, h, label);
  if (blob < 0 || size < 50) {
    if (w == h) return Circle{0.5f * w, 0.5f * h, 0.5f * w};
    throw Error(where, "no painted sphere found against the background");
  }
  const Circle c = fit_outline(label, blob, outside, w, h, where);
  // A full-frame matcap (Blender's, say) has no uniform background to find its disk against: where the fit
  // reaches well outside a square image, the disk is the one inscribed in it.
  const bool overreaches =
      c.cx - c.r < -2.0f || c.cy - c.r < -2.0f || c.cx + c.r > w + 2.0f || c.cy + c.r > h + 2.0f;
  if (overreaches && w == h) return Circle{0.5f * w, 0.5f * h, 0.5f * w};
  if (c.r < 4.0f) throw Error(where, "the painted sphere is too small (radius under 4 pixels)");
  return c;
}

SphereMap from_lit_sphere(const Image& painting, std::optional<Circle> circle, int size, Parameterization p,
                          const std::string& where) {
  const Circle c = circle ? *circle : find_disk(painting, where);
  if (!(c.r >= 4.0f)) throw Error(where, "the circle's radius must be at least 4 pixels");
  if (c.cx - c.r < -1.0f || c.cy - c.r < -1.0f || c.cx + c.r > painting.width + 1.0f ||
      c.cy + c.r > painting.height + 1.0f)
    throw Error(where, "the circle reaches outside the image");
  // Sample slightly inside the painted rim so its antialiased edge does not bring in the background.
  const float reach = std::max(0.0f, c.r - 0.5f);
  return make_sphere_map(size, p, [&](const glm::vec3& n) {
    return glm::vec3(painting.sample({c.cx + reach * n.x, c.cy - reach * n.y}));
  });
}

}  // namespace airbrush
