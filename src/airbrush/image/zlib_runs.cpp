#include "airbrush/image/zlib_runs.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>

namespace airbrush {
namespace {

constexpr int kEndOfBlock = 256;
constexpr std::uint32_t kAdlerBase = 65521;
// Adler-32's sums over runs are kept in 64 bits and reduced modulo its base only once a run has taken s2
// past this (s1 stays under 2^32, s2 under 2^64).
constexpr std::uint64_t kAdlerReduceAt = 1ull << 56;

// RFC 1951 3.2.5: the length codes 257..285, their base lengths and extra bits.
constexpr std::array<std::uint16_t, 29> kLengthBase = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                                       15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                                       67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<std::uint8_t, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                       2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
// The order in which the code length code's lengths are sent (RFC 1951 3.2.7).
constexpr std::array<std::uint8_t, 19> kCodeLengthOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                           11, 4,  12, 3, 13, 2, 14, 1, 15};

// The length code (0..28, for symbol 257 + it) of each match length 3..258.
const std::array<std::uint8_t, 259>& length_codes() {
  static const std::array<std::uint8_t, 259> codes = [] {
    std::array<std::uint8_t, 259> c{};
    for (int n = 3; n <= 258; ++n) {
      int code = 0;
      while (code < 27 && kLengthBase[code + 1] <= n) ++code;  // 284 ends at 257: 258 is 285's alone
      c[n] = static_cast<std::uint8_t>(n == 258 ? 28 : code);
    }
    return c;
  }();
  return codes;
}

// Huffman code lengths for the symbols of freq (0: unused), at most `limit` bits: a complete prefix code
// over two symbols or more (a used one alone is given a partner), as inflaters require. Where the optimal
// code would be deeper than the limit, the frequencies are halved (the rare ones kept at 1) and the code
// built again, which bounds its depth.
void code_lengths(const std::uint32_t* freq, int n, int limit, std::uint8_t* lengths) {
  std::vector<std::uint32_t> f(freq, freq + n);
  std::vector<int> symbols, parent;
  std::vector<std::uint64_t> weight;
  std::vector<std::uint8_t> depth;
  for (;;) {
    symbols.clear();
    for (int s = 0; s < n; ++s)
      if (f[s]) symbols.push_back(s);
    for (int s = 0; symbols.size() < 2; ++s)
      if (!f[s]) f[s] = 1, symbols.push_back(s);
    std::sort(symbols.begin(), symbols.end(),
              [&](int a, int b) { return f[a] != f[b] ? f[a] < f[b] : a < b; });
    // Two queues: the leaves in order of weight, and the joined nodes, made in order of weight.
    const int m = static_cast<int>(symbols.size());
    weight.assign(std::size_t(2 * m - 1), 0);
    parent.assign(std::size_t(2 * m - 1), -1);
    for (int i = 0; i < m; ++i) weight[std::size_t(i)] = f[std::size_t(symbols[std::size_t(i)])];
    int leaf = 0, joined = m;
    const auto take = [&](int made) {
      const bool from_leaves =
          leaf < m && (joined >= made || weight[std::size_t(leaf)] <= weight[std::size_t(joined)]);
      return from_leaves ? leaf++ : joined++;
    };
    for (int made = m; made < 2 * m - 1; ++made) {
      const int a = take(made), b = take(made);
      weight[std::size_t(made)] = weight[std::size_t(a)] + weight[std::size_t(b)];
      parent[std::size_t(a)] = parent[std::size_t(b)] = made;
    }
    depth.assign(std::size_t(2 * m - 1), 0);
    int deepest = 0;
    for (int i = 2 * m - 3; i >= 0; --i) {  // a node's parent comes after it
      depth[std::size_t(i)] = static_cast<std::uint8_t>(depth[std::size_t(parent[std::size_t(i)])] + 1);
      deepest = std::max<int>(deepest, depth[std::size_t(i)]);
    }
    if (deepest <= limit) {
      std::fill(lengths, lengths + n, std::uint8_t{0});
      for (int i = 0; i < m; ++i) lengths[symbols[std::size_t(i)]] = depth[std::size_t(i)];
      return;
    }
    for (std::uint32_t& v : f)
      if (v) v = std::max<std::uint32_t>(1, v >> 1);
  }
}

// The canonical codes of `lengths` (RFC 1951 3.2.2), bit-reversed: deflate sends a code's first bit first
// into a stream packed from each byte's low bit.
void canonical_codes(const std::uint8_t* lengths, int n, std::uint16_t* codes) {
  int count[16] = {}, next[16] = {};
  for (int s = 0; s < n; ++s) ++count[lengths[s]];
  count[0] = 0;
  for (int len = 1, code = 0; len < 16; ++len) next[len] = code = (code + count[len - 1]) << 1;
  for (int s = 0; s < n; ++s) {
    const int len = lengths[s];
    if (!len) continue;
    unsigned code = static_cast<unsigned>(next[len]++), reversed = 0;
    for (int b = 0; b < len; ++b, code >>= 1) reversed = (reversed << 1) | (code & 1u);
    codes[s] = static_cast<std::uint16_t>(reversed);
  }
}

}  // namespace

ZlibRunsEncoder::ZlibRunsEncoder(std::string& out) : out_(out) {
  out_.append("\x78\x01", 2);  // deflate, 32K window, no dictionary, "fastest"; a multiple of 31
  tokens_.resize(kBlockTokens);
}

void ZlibRunsEncoder::sum_run(std::uint8_t value, std::size_t n) {
  // n bytes of one value in closed form: s1 gains n * value, s2 gains n * s1 + value * n(n+1)/2.
  if (n >= (1u << 16)) {  // modulo the base first, where the products could overflow
    const std::uint64_t nm = n % kAdlerBase;
    const std::uint64_t triangle =
        n % 2 == 0 ? (n / 2 % kAdlerBase) * ((n + 1) % kAdlerBase) : nm * ((n + 1) / 2 % kAdlerBase);
    s1_ %= kAdlerBase, s2_ %= kAdlerBase;
    s2_ = (s2_ + nm * s1_ % kAdlerBase + triangle % kAdlerBase * value) % kAdlerBase;
    s1_ = (s1_ + nm * value) % kAdlerBase;
    return;
  }
  s2_ += n * s1_ + value * (n * (n + 1) / 2);
  s1_ += n * value;
  if (s2_ >= kAdlerReduceAt || s1_ >= (1ull << 31)) reduce_sums();
}

void ZlibRunsEncoder::reduce_sums() {
  s1_ %= kAdlerBase, s2_ %= kAdlerBase;
}

void ZlibRunsEncoder::run(std::size_t n) {
  const auto& codes = length_codes();
  for (; n >= 3; n -= std::min<std::size_t>(n, 258)) {
    const std::size_t m = std::min<std::size_t>(n, 258);
    tokens_[token_count_++] = static_cast<std::uint16_t>(256 + m);
    ++lit_freq_[257 + codes[m]];
    if (token_count_ == kBlockTokens) flush_block(false);
  }
  for (; n > 0; --n) literal(static_cast<std::uint8_t>(last_));
}

void ZlibRunsEncoder::add(const std::uint8_t* data, std::size_t n) {
  reduce_sums();
  const uLong adler = adler32_z(uLong(s2_ << 16 | s1_), data, n);
  s1_ = adler & 0xffff, s2_ = adler >> 16;
  // The literals' loop on locals (the compiler cannot keep members in registers across the token stores).
  std::uint16_t* const tokens = tokens_.data();
  std::size_t count = token_count_;
  int last = last_;
  const auto store = [&] { token_count_ = count, last_ = last; };
  for (std::size_t i = 0; i < n;) {
    const std::uint8_t b = data[i];
    // A run (three of the last byte at least: a match's shortest) is rare amid a figure's literals and long
    // where it is: tested in one go, so that the literals' branch is predictable.
    const bool starts_run = i + 2 < n && ((b == last) & (data[i + 1] == b) & (data[i + 2] == b));
    if (!starts_run) {
      tokens[count++] = b;
      ++lit_freq_[b];
      last = b;
      ++i;
      if (count == kBlockTokens) {
        store();
        flush_block(false);
        count = 0;
      }
      continue;
    }
    std::size_t j = i + 3;
    const std::uint64_t pattern = 0x0101010101010101ull * b;
    for (std::uint64_t word; j + 8 <= n; j += 8) {
      std::memcpy(&word, data + j, 8);
      if (word != pattern) break;
    }
    while (j < n && data[j] == b) ++j;
    store();
    run(j - i);
    count = token_count_;
    i = j;
  }
  store();
}

void ZlibRunsEncoder::add_run(std::uint8_t value, std::size_t n) {
  if (n == 0) return;
  sum_run(value, n);
  if (last_ != value) literal(value), --n;
  run(n);
}

void ZlibRunsEncoder::flush_block(bool last) {
  ++lit_freq_[kEndOfBlock];
  std::uint8_t lit_len[286], cl_len[19];
  std::uint16_t lit_code[286] = {}, cl_code[19] = {};
  code_lengths(lit_freq_, 286, 15, lit_len);
  canonical_codes(lit_len, 286, lit_code);
  int lit_count = 286;
  while (lit_len[lit_count - 1] == 0) --lit_count;  // at least 257: the end of block is always used
  // Distance 1 is the only one used: two codes of one bit (a complete code), the first for it.
  const std::uint8_t dist_len[2] = {1, 1};

  // The code lengths, run-length coded with symbols 16 (repeat the last 3-6 times), 17 and 18 (3-10 and
  // 11-138 zeros), each with its extra bits.
  std::vector<std::uint8_t> all(lit_len, lit_len + lit_count);
  all.insert(all.end(), dist_len, dist_len + 2);
  std::vector<std::pair<std::uint8_t, std::uint8_t>> cl;  // symbol, extra value
  std::uint32_t cl_freq[19] = {};
  for (std::size_t i = 0; i < all.size();) {
    const std::uint8_t v = all[i];
    std::size_t n = 1;
    while (i + n < all.size() && all[i + n] == v) ++n;
    i += n;
    if (v == 0) {
      for (; n >= 11; n -= std::min<std::size_t>(n, 138))
        cl.push_back({18, std::uint8_t(std::min<std::size_t>(n, 138) - 11)});
      if (n >= 3) cl.push_back({17, std::uint8_t(n - 3)}), n = 0;
    } else {
      cl.push_back({v, 0}), --n;
      for (; n >= 3; n -= std::min<std::size_t>(n, 6))
        cl.push_back({16, std::uint8_t(std::min<std::size_t>(n, 6) - 3)});
    }
    for (; n > 0; --n) cl.push_back({v, 0});
  }
  for (const auto& [symbol, extra] : cl) ++cl_freq[symbol];
  code_lengths(cl_freq, 19, 7, cl_len);
  canonical_codes(cl_len, 19, cl_code);
  int cl_count = 19;
  while (cl_count > 4 && cl_len[kCodeLengthOrder[std::size_t(cl_count - 1)]] == 0) --cl_count;

  put(last ? 1u : 0u, 1);
  put(2, 2);  // dynamic Huffman codes
  put(std::uint32_t(lit_count - 257), 5);
  put(1, 5);  // two distance codes
  put(std::uint32_t(cl_count - 4), 4);
  for (int i = 0; i < cl_count; ++i) put(cl_len[kCodeLengthOrder[std::size_t(i)]], 3);
  for (const auto& [symbol, extra] : cl) {
    put(cl_code[symbol], cl_len[symbol]);
    if (symbol >= 16) put(extra, symbol == 16 ? 2 : symbol == 17 ? 3 : 7);
  }
  // Each token's whole code at once: a literal's; a match's length code, extra bits and distance code (0,
  // one bit). Then the tokens, 32 bits at a time, from registers rather than through put().
  const auto& codes = length_codes();
  std::uint32_t token_bits[256 + 259];
  std::uint8_t token_length[256 + 259] = {};
  for (int t = 0; t < 256; ++t) token_bits[t] = lit_code[t], token_length[t] = lit_len[t];
  for (int n = 3; n <= 258; ++n) {
    const int c = codes[std::size_t(n)], symbol = 257 + c;
    token_bits[256 + n] = lit_code[symbol] | std::uint32_t(n - kLengthBase[std::size_t(c)])
                                                 << lit_len[symbol];
    token_length[256 + n] = std::uint8_t(lit_len[symbol] + kLengthExtra[std::size_t(c)] + 1);
  }
  // Written through a pointer into room made for the block (a token is 21 bits at most) rather than
  // appended word by word.
  std::size_t at = out_.size();
  out_.resize(at + 3 * token_count_ + 8);
  char* const room = out_.data();
  std::uint64_t bits = bits_;
  int count = bit_count_;
  for (std::size_t i = 0; i < token_count_; ++i) {
    const std::uint16_t t = tokens_[i];
    bits |= std::uint64_t(token_bits[t]) << count;
    count += token_length[t];
    if (count >= 32) {
      room[at] = char(bits), room[at + 1] = char(bits >> 8), room[at + 2] = char(bits >> 16);
      room[at + 3] = char(bits >> 24);
      at += 4;
      bits >>= 32;
      count -= 32;
    }
  }
  out_.resize(at);
  bits_ = bits, bit_count_ = count;
  put(lit_code[kEndOfBlock], lit_len[kEndOfBlock]);
  token_count_ = 0;
  std::fill(std::begin(lit_freq_), std::end(lit_freq_), 0u);
}

void ZlibRunsEncoder::finish() {
  if (finished_) return;
  finished_ = true;
  flush_block(true);
  while (bit_count_ > 0) {
    out_.push_back(char(bits_));
    bits_ >>= 8;
    bit_count_ = std::max(0, bit_count_ - 8);
  }
  reduce_sums();
  const auto adler = std::uint32_t(s2_ << 16 | s1_);
  const char tail[4] = {char(adler >> 24), char(adler >> 16), char(adler >> 8), char(adler)};
  out_.append(tail, 4);
}

}  // namespace airbrush
