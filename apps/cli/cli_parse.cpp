#include "cli_parse.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"

namespace airbrush::cli {
namespace {

/// A whole non-negative decimal number, or nullopt.
std::optional<int> parse_index(const std::string& text) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

}  // namespace

glm::vec3 parse_vec3(const std::string& text, const std::string& key) {
  glm::vec3 v(0.0f);
  std::size_t start = 0;
  const auto bad = [&] { return Error::in_field(key, "expected X,Y,Z, got '" + printable_line(text) + "'"); };
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = text.find(',', start);
    if ((k < 2) == (comma == std::string::npos)) throw bad();
    const std::string part =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const char* first = part.data();
    if (!part.empty() && part[0] == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, part.data() + part.size(), v[k]);
    if (ec != std::errc() || ptr != part.data() + part.size() || !std::isfinite(v[k])) throw bad();
    start = comma + 1;
  }
  return v;
}

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  const auto whole = [](std::string_view t, int& out) {
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && ec == std::errc() && p == t.data() + t.size();
  };
  const std::string_view all(text);
  if (x == std::string::npos || !whole(all.substr(0, x), w) || !whole(all.substr(x + 1), h))
    throw Error::in_field("size",
                          "expected WxH, whole numbers of pixels, got '" + printable_line(text) + "'");
  return {w, h};
}

FrameRange parse_frames(const std::string& text, int turntable) {
  const int n = std::max(turntable, 1);
  if (text.empty()) return {0, n - 1};
  if (turntable < 1) throw Error::in_field("frames", "needs a sequence: --turntable N or --camera-path");
  const std::size_t colon = text.find(':');
  const auto first = parse_index(text.substr(0, colon));
  const auto last = colon == std::string::npos ? first : parse_index(text.substr(colon + 1));
  if (!first || !last)
    throw Error::in_field("frames", "expected A:B or A, frame numbers from 0, got '" + text + "'");
  if (*first > *last)
    throw Error::in_field("frames", "the first frame " + std::to_string(*first) + " is after the last");
  if (*last >= n)
    throw Error::in_field("frames", "frame " + std::to_string(*last) + " is past the sequence's last frame " +
                                        std::to_string(n - 1));
  return {*first, *last};
}

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard s;
  const auto number = [](std::string_view t, int& out) {
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
    return !t.empty() && ec == std::errc() && p == t.data() + t.size();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !number(all.substr(0, slash), s.index) ||
      !number(all.substr(slash + 1), s.count) || s.count < 1 || s.index < 0 || s.index >= s.count)
    throw Error::in_field("shard", "expected I/N with 0 <= I < N, got '" + text + "'");
  return s;
}

}  // namespace airbrush::cli
