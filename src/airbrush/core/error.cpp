#include "airbrush/core/error.h"

#include <cstdio>

namespace airbrush {

Error Error::within(const std::string& prefix) const {
  if (prefix.empty()) return *this;
  return Error(where_.empty() ? prefix : prefix + ": " + where_, problem_, kind_);
}

std::string Error::message_as_options() const {
  if (!field_) return what();
  std::string option = "--" + where_;
  for (char& c : option)
    if (c == '_') c = '-';
  return option + ": " + problem_;
}

std::string printable_line(std::string_view text, std::size_t max_chars) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
    if (out.size() > max_chars) {
      out.resize(max_chars - 3);
      out += "...";
      break;
    }
  }
  return out;
}

}  // namespace airbrush
