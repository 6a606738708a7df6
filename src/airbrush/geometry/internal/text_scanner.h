// TextScanner: whitespace-separated tokens from text in memory, for the ASCII mesh readers. Internal.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "airbrush/core/error.h"

namespace airbrush::detail {

/// Whether `v` is a whole number from 0 to `max`: false for NaN, so a count or index read as "nan" is refused
/// before it is cast (a NaN cast to an integer is undefined behaviour).
inline bool is_whole_in(double v, double max) {
  return v >= 0.0 && v <= max && v == std::floor(v);
}

class TextScanner {
 public:
  TextScanner(std::string_view text, std::string where) : text_(text), where_(std::move(where)) {}

  /// The next token, or nullopt at the end. `#` starts a comment to the end of the line when comments are on.
  std::optional<std::string_view> next_word() {
    skip_space();
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  /// The next token as a number; throws Error naming `what` at the end of the text or on garbage.
  double next_number(const char* what) {
    auto word = next_word();
    if (!word) throw Error(where_, std::string("file is truncated while reading ") + what);
    double value = 0.0;
    const char* first = word->data();
    const char* last = first + word->size();
    if (first != last && *first == '+') ++first;
    auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) {
      if (ec == std::errc::result_out_of_range) return value;
      throw Error(where_, "expected a number for " + std::string(what) + ", found '" +
                              std::string(word->substr(0, 32)) + "'");
    }
    return value;
  }

  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  void set_comments(bool on) { comments_ = on; }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
  }
  void skip_space() {
    for (;;) {
      while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
      if (comments_ && pos_ < text_.size() && text_[pos_] == '#') {
        skip_line();
        continue;
      }
      return;
    }
  }

  std::string_view text_;
  std::string where_;
  std::size_t pos_ = 0;
  bool comments_ = false;
};

}  // namespace airbrush::detail
