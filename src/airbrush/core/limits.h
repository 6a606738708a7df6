// The documented limits on what airbrush reads and makes, checked before anything is allocated for it.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstddef>

namespace airbrush {

/// Any input file (mesh, image, painting, look, regions spec, jobs file) may be at most this large.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{2} << 30;  // 2 GiB
/// A gzip-compressed mesh may inflate to at most this much; checked while inflating.
inline constexpr std::size_t kMaxInflatedBytes = std::size_t{1} << 30;  // 1 GiB
/// Past this much inflated output, a gzip file may inflate to at most kMaxInflationRatio times its own size.
/// Meshes compress 2 to 10 times; deflate's limit is about 1032 times, which is what a bomb (a file padded
/// with millions of empty lines or zeros) reaches. Refusing it early answers in milliseconds, not minutes.
inline constexpr std::size_t kInflationRatioAppliesPast = std::size_t{64} << 20;  // 64 MiB
inline constexpr std::size_t kMaxInflationRatio = 100;
/// A mesh may have at most this many vertices and triangles (checked from a file's counts before reading).
inline constexpr std::size_t kMaxMeshElements = 20'000'000;
/// A JSON file (look, spec, glTF) may nest at most this deep.
inline constexpr int kMaxJsonDepth = 64;
/// A rendered image: at most this many pixels a side and in all (8K UHD, 7680x4320, fits), so that the
/// multisampled framebuffers stay within about 2 GB.
inline constexpr int kMaxRenderSide = 8192;
inline constexpr long long kMaxRenderPixels = 33'554'432;  // 32 Mi

/// Whether `d` is finite and fits in a float (1e39 is finite as a double, not as a float): every number read
/// from a file or the command line into a float is checked so, in the type it is stored in.
inline bool fits_float(double d) {
  return std::isfinite(d) && std::abs(d) <= static_cast<double>(FLT_MAX);
}

}  // namespace airbrush
