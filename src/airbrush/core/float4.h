// float4: four floats in one SIMD register, through the GCC/Clang vector extension, for the hot loops that
// add up RGBA samples. glm::vec4 compiles to scalar code at x86-64's baseline (SSE2) unless glm's aligned
// types are forced on, which would change the layout of every glm::vec3 in the project; so glm::vec4 stays
// the storage type and float4 is used in registers only. On targets without SIMD the compiler lowers it to
// scalar code, with the same results.
#pragma once

#include <cstring>

#include <glm/vec4.hpp>

namespace airbrush {

using float4 = float __attribute__((vector_size(16)));

/// The four components of v, in order.
inline float4 load4(const glm::vec4& v) {
  float4 r;
  std::memcpy(&r, &v, sizeof r);
  return r;
}
/// Writes the four components of r into v.
inline void store4(glm::vec4& v, float4 r) {
  std::memcpy(&v, &r, sizeof r);
}
/// v += r.
inline void add4(glm::vec4& v, float4 r) {
  store4(v, load4(v) + r);
}

}  // namespace airbrush
