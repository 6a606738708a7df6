#include "airbrush/core/json_object.h"

#include <climits>
#include <cmath>
#include <cstdint>

#include <algorithm>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"
#include "airbrush/core/read_file.h"

namespace airbrush {

nlohmann::json read_json_file(const std::string& path, const char* what) {
  return parse_json_text(read_file_bytes(path, what), path);
}

void check_json_depth(std::string_view text, const std::string& where) {
  // Brackets inside strings are skipped.
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw Error(where, "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

nlohmann::json parse_json_text(std::string_view text, const std::string& path) {
  // Depth first, so that a hostile file cannot recurse the parser off the stack.
  check_json_depth(text, path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::out_of_range&) {
    throw Error(path, "not valid JSON: a number too large to read (such as 1e999)");
  } catch (const nlohmann::json::parse_error& e) {
    // Line and column of the byte where parsing failed.
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const std::size_t column = line_start == std::string::npos || at == 0 ? at + 1 : at - line_start;
    throw Error(path, "not valid JSON: syntax error at line " + std::to_string(line) + ", column " +
                          std::to_string(column));
  }
}

JsonObject::JsonObject(const nlohmann::json& j, std::string where, std::string path)
    : json_(j), where_(std::move(where)), path_(std::move(path)) {
  if (!j.is_object())
    throw Error(where_, (path_.empty() ? std::string("the file") : path_) + ": expected an object");
}

void JsonObject::fail(const std::string& key, const std::string& what) const {
  throw Error(where_, path_of(key) + ": " + what);
}

const nlohmann::json& JsonObject::get(const std::string& key) {
  if (!json_.contains(key)) fail(key, "missing");
  used_.insert(key);
  return json_.at(key);
}

std::string JsonObject::required_string(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_string()) fail(key, "expected a string");
  return v.get<std::string>();
}

std::string JsonObject::optional_string(const std::string& key, const std::string& fallback) {
  return has(key) ? required_string(key) : fallback;
}

int JsonObject::optional_int(const std::string& key, int fallback) {
  if (!has(key)) return fallback;
  const auto& v = get(key);
  if (!v.is_number_integer()) fail(key, "expected a whole number");
  // Read wide, so that 2^32 + 8 is out of range rather than 8.
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT_MAX)
                             : v.get<std::int64_t>() < INT_MIN || v.get<std::int64_t>() > INT_MAX)
    fail(key, "out of range");
  return static_cast<int>(v.get<std::int64_t>());
}

float JsonObject::required_float(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_number()) fail(key, "expected a number");
  const double d = v.get<double>();
  // Checked as the float it is stored in: 1e39 is finite as a double but not as a float.
  if (!fits_float(d)) fail(key, "expected a finite number (at most 3.4e38)");
  return static_cast<float>(d);
}

float JsonObject::optional_float(const std::string& key, float fallback) {
  return has(key) ? required_float(key) : fallback;
}

bool JsonObject::optional_bool(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const auto& v = get(key);
  if (!v.is_boolean()) fail(key, "expected true or false");
  return v.get<bool>();
}

const nlohmann::json& JsonObject::required_array(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_array()) fail(key, "expected an array");
  return v;
}

std::vector<std::array<float, 3>> JsonObject::required_points(const std::string& key, int dim,
                                                              std::size_t count) {
  const auto& v = required_array(key);
  if (v.size() != count) fail(key, "expected " + std::to_string(count) + " points");
  std::vector<std::array<float, 3>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = key + "[" + std::to_string(i) + "]";
    if (!v[i].is_array() || v[i].size() != static_cast<std::size_t>(dim))
      fail(at, "expected " + std::to_string(dim) + " numbers");
    std::array<float, 3> p{0, 0, 0};
    for (int k = 0; k < dim; ++k) {
      if (!v[i][k].is_number() || !fits_float(v[i][k].get<double>())) fail(at, "expected finite numbers");
      p[k] = v[i][k].get<float>();
    }
    out.push_back(p);
  }
  return out;
}

std::optional<std::array<float, 3>> JsonObject::optional_triple(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const nlohmann::json& v = get(key);
  if (!v.is_array() || v.size() != 3) fail(key, "expected [x, y, z]");
  std::array<float, 3> out{};
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number() || !fits_float(v[k].get<double>())) fail(key, "expected finite numbers");
    out[k] = v[k].get<float>();
  }
  return out;
}

std::optional<JsonObject> JsonObject::optional_object(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return JsonObject(get(key), where_, path_of(key));
}

const nlohmann::json* JsonObject::optional_raw(const std::string& key) {
  return has(key) ? &get(key) : nullptr;
}

void JsonObject::finish() const {
  for (auto it = json_.begin(); it != json_.end(); ++it)
    if (!used_.count(it.key())) fail(it.key(), "unknown key");
}

}  // namespace airbrush
