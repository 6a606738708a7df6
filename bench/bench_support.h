// Helpers for the benchmarks: the shared data folder and a memory-bandwidth floor measured in the same run.
#pragma once

#include <algorithm>
#include <array>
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

/// Times `fn` and `floor` alternately, `runs` pairs, and returns the median of fn's time over floor's in each
/// pair (and each one's median time): on a noisy machine both halves of a pair see the same load, so the
/// ratio is steadier than one of two medians taken apart.
template <class Fn, class Floor>
std::array<double, 3> median_ratio(int runs, Fn&& fn, Floor&& floor) {
  std::vector<double> ratio, fn_s, floor_s;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    floor();
    const auto t1 = std::chrono::steady_clock::now();
    fn();
    const auto t2 = std::chrono::steady_clock::now();
    floor_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    fn_s.push_back(std::chrono::duration<double>(t2 - t1).count());
    ratio.push_back(fn_s.back() / floor_s.back());
  }
  for (std::vector<double>* v : {&ratio, &fn_s, &floor_s}) std::sort(v->begin(), v->end());
  return {ratio[ratio.size() / 2], fn_s[fn_s.size() / 2], floor_s[floor_s.size() / 2]};
}

}  // namespace airbrush::bench
