// The command line's value parsers: vectors, sizes, frame ranges, shards. No GL and no CLI11, so the fuzzer
// links them alone (fuzz/fuzz_cli_parsers.cpp).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include <glm/vec3.hpp>

namespace airbrush::cli {

/// Parses "X,Y,Z" into a vector of finite floats; throws Error::in_field(key) otherwise.
glm::vec3 parse_vec3(const std::string& text, const std::string& key);

/// Parses --size "WxH" into two whole numbers (their range is ViewRequest's rule, `checked`). Throws
/// Error::in_field("size").
std::pair<int, int> parse_size(const std::string& text);

/// Frames first..last (inclusive) of a job: of its turntable, or the single frame 0 without one.
struct FrameRange {
  int first = 0, last = 0;
  int count() const { return last - first + 1; }
};

/// Parses `--frames A:B` (or `A`, one frame) for an N-frame turntable: 0 <= A <= B < N. An empty text is
/// every frame. Throws Error::in_field("frames").
FrameRange parse_frames(const std::string& text, int turntable);

/// A shard of a batch: the jobs whose index mod count is index.
struct Shard {
  int index = 0, count = 1;
};
/// Parses --shard "I/N" with 0 <= I < N. Throws Error::in_field("shard").
Shard parse_shard(const std::string& text);

}  // namespace airbrush::cli
