// Helpers for the benchmarks: the shared data folder and a memory-bandwidth floor measured in the same run.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace airbrush::bench {

inline std::string shared_path(const std::string& relative) {
  const auto p = std::filesystem::path(AIRBRUSH_SHARED_DATA) / relative;
  return std::filesystem::exists(p) ? p.string() : std::string();
}

/// Single-thread copy bandwidth in bytes per second, counting read plus write, best of several 64 MiB copies.
inline double copy_bandwidth() {
  const std::size_t n = std::size_t{64} << 20;
  std::vector<char> a(n, 1), b(n, 0);
  double best = 1e30;
  for (int i = 0; i < 8; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    std::memcpy(b.data(), a.data(), n);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
    a[i] = b[n - 1 - i];
  }
  return 2.0 * static_cast<double>(n) / best;
}

template <class Fn>
double median_seconds(int runs, Fn&& fn) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace airbrush::bench
