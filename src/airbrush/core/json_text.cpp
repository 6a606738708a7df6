#include "airbrush/core/json_text.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <vector>

namespace airbrush {
namespace {

// The shortest decimal that reads back as f (std::to_chars' guarantee), as JSON: with a ".0" where it would
// otherwise read as an integer.
std::string float_text(float f) {
  char text[64];
  const auto end = std::to_chars(text, text + sizeof text, f).ptr;
  std::string s(text, end);
  if (s.find_first_of(".eE") == std::string::npos && s.find_first_not_of("-0123456789") == std::string::npos)
    s += ".0";
  return s;
}

// A writer of its own rather than nlohmann's dump: that one prints doubles with Grisu2, which is often one
// or two digits longer than the shortest form (231.03613f as 231.03613000000001), and knows no key order.
void write(const nlohmann::json& j, std::span<const std::string_view> key_order, int indent, int depth,
           std::string& out) {
  const bool pretty = indent >= 0;
  auto newline = [&](int level) {
    if (pretty) out += '\n' + std::string(std::size_t(indent * level), ' ');
  };
  if (j.is_object() && !j.empty()) {
    auto rank = [&](const std::string& key) {
      return std::size_t(std::find(key_order.begin(), key_order.end(), key) - key_order.begin());
    };
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());  // alphabetical already
    std::stable_sort(keys.begin(), keys.end(),
                     [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
    out += '{';
    for (std::size_t i = 0; i < keys.size(); ++i) {
      newline(depth + 1);
      out += nlohmann::json(keys[i]).dump() + (pretty ? ": " : ":");
      write(j.at(keys[i]), key_order, indent, depth + 1, out);
      if (i + 1 < keys.size()) out += ',';
    }
    newline(depth);
    out += '}';
  } else if (j.is_array() && !j.empty()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      newline(depth + 1);
      write(j[i], key_order, indent, depth + 1, out);
      if (i + 1 < j.size()) out += ',';
    }
    newline(depth);
    out += ']';
  } else if (j.is_number_float()) {
    out += float_text(static_cast<float>(j.get<double>()));
  } else {
    out += j.dump();  // strings (escaped), integers, booleans, null, {} and []
  }
}

}  // namespace

double float_as_written(float f) {
  return std::strtod(float_text(f).c_str(), nullptr);
}

void write_floats_as_written(nlohmann::json& j) {
  if (j.is_number_float()) {
    j = float_as_written(static_cast<float>(j.get<double>()));
  } else if (j.is_structured()) {
    for (auto& child : j) write_floats_as_written(child);
  }
}

std::string dump_in_order(const nlohmann::json& j, std::span<const std::string_view> key_order, int indent) {
  std::string out;
  write(j, key_order, indent, 0, out);
  return out;
}

}  // namespace airbrush
