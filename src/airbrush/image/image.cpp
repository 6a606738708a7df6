#include "airbrush/image/image.h"

#include <algorithm>
#include <cmath>

namespace airbrush {

glm::vec4 Image::sample(glm::vec2 xy) const {
  if (empty()) return glm::vec4(0.0f);
  // NaN-safe clamps (std::clamp passes NaN through, and a NaN cast to int indexes anywhere).
  const float x = xy.x - 0.5f, y = xy.y - 0.5f;
  const float fx = x > 0.0f ? std::min(x, float(width - 1)) : 0.0f;
  const float fy = y > 0.0f ? std::min(y, float(height - 1)) : 0.0f;
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const float tx = fx - x0, ty = fy - y0;
  const glm::vec4 top = at(x0, y0) * (1 - tx) + at(x1, y0) * tx;
  const glm::vec4 bottom = at(x0, y1) * (1 - tx) + at(x1, y1) * tx;
  return top * (1 - ty) + bottom * ty;
}

}  // namespace airbrush
