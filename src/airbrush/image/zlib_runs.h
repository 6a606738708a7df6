// ZlibRunsEncoder: a zlib stream (RFC 1950, deflate RFC 1951) of literals and runs, for PNG rows that are
// mostly zeros. Written here rather than taken from zlib or libpng (why it is not a Debian package): a
// rendered frame's rows, Up-filtered, are about 95% zero bytes in long runs, and zlib's fastest strategy
// (Z_RLE) still copies every byte into its window, scans it byte by byte and sums it. A 1024x1280 head
// frame took 18 ms to PNG through libpng and zlib (Z_RLE, level 3; libdeflate 1.14 was slower), more than a
// turntable can hide behind its rendering (issue 31); through this, 4.4 ms, for a file of 184 KB against
// 212 KB (December 2026). It skips runs eight bytes at a time, sums them in closed form, and codes each
// block with Huffman codes of its own, as zlib does. Its matches are runs (distance one), as Z_RLE's; any
// inflater reads the stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace airbrush {

class ZlibRunsEncoder {
 public:
  /// Appends the zlib stream to `out` (its header at once, the rest as blocks fill, the end at finish()).
  explicit ZlibRunsEncoder(std::string& out);
  ZlibRunsEncoder(const ZlibRunsEncoder&) = delete;
  ZlibRunsEncoder& operator=(const ZlibRunsEncoder&) = delete;

  /// The next n bytes of the uncompressed stream; a run of the byte before (three or more) becomes matches.
  void add(const std::uint8_t* data, std::size_t n);
  /// The next n bytes of the stream, each `value`: add() of that many, without reading them.
  void add_run(std::uint8_t value, std::size_t n);
  /// Ends the stream (the last block and the Adler-32 of everything added). Nothing may be added after.
  void finish();

 private:
  // A block's codes adapt to its part of the picture; its tokens (64 KiB) stay under malloc's threshold for
  // a mapping of its own, whose fresh pages fault.
  static constexpr std::size_t kBlockTokens = 1 << 15;

  void literal(std::uint8_t value) {
    tokens_[token_count_++] = value;
    ++lit_freq_[value];
    last_ = value;
    if (token_count_ == kBlockTokens) flush_block(false);
  }
  void run(std::size_t n);  // n more of the last byte, as matches (and literals for a remainder under 3)
  void sum_run(std::uint8_t value, std::size_t n);  // Adler-32 of n bytes of `value`
  void reduce_sums();
  void flush_block(bool last);
  // `count` (at most 32) more bits of the stream, the first its lowest.
  void put(std::uint32_t bits, int count) {
    bits_ |= std::uint64_t(bits) << bit_count_;
    bit_count_ += count;
    if (bit_count_ >= 32) {
      const char word[4] = {char(bits_), char(bits_ >> 8), char(bits_ >> 16), char(bits_ >> 24)};
      out_.append(word, 4);
      bits_ >>= 32;
      bit_count_ -= 32;
    }
  }

  std::string& out_;
  std::vector<std::uint16_t> tokens_;  // 0..255 a literal; 256 + n a match of n (3..258) at distance 1
  std::size_t token_count_ = 0;        // of tokens_, in the block so far
  std::uint32_t lit_freq_[286] = {};
  int last_ = -1;                  // the last byte of the stream, -1 before the first
  std::uint64_t s1_ = 1, s2_ = 0;  // Adler-32's sums (zlib's for literal bytes; runs' in closed form)
  std::uint64_t bits_ = 0;
  int bit_count_ = 0;
  bool finished_ = false;
};

}  // namespace airbrush
