// JsonObject: strict reading of one JSON object, for the versioned file formats (looks, region specs).
//
// Each accessor names the JSON path in its errors ("look.json: lines.ridge.width: expected a number"), and
// finish() rejects any key that no accessor asked for, so a typo in a file is an error, not a silent default.
#pragma once

#include <array>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace airbrush {

/// Reads and parses the JSON file at `path` (read_file_bytes' checks; `what` names what it should be).
/// Nesting deeper than kMaxJsonDepth is refused before parsing. Errors name the path, and the line and column
/// of a syntax error.
nlohmann::json read_json_file(const std::string& path, const char* what);
/// Parses JSON text with the same depth limit and messages; `where` names its file.
nlohmann::json parse_json_text(std::string_view text, const std::string& where);
/// Throws Error naming `where` when JSON text nests deeper than kMaxJsonDepth (without parsing it, and
/// without recursion): the check every JSON reader makes before it parses.
void check_json_depth(std::string_view text, const std::string& where);

class JsonObject {
 public:
  /// `where` is the file, `path` the JSON path of this object ("" for the root). Throws unless j is an
  /// object.
  JsonObject(const nlohmann::json& j, std::string where, std::string path);

  bool has(const std::string& key) const { return json_.contains(key); }
  std::string required_string(const std::string& key);
  std::string optional_string(const std::string& key, const std::string& fallback);
  int optional_int(const std::string& key, int fallback);
  float optional_float(const std::string& key, float fallback);
  float required_float(const std::string& key);
  bool optional_bool(const std::string& key, bool fallback);
  const nlohmann::json& required_array(const std::string& key);
  /// An array of exactly `count` arrays of `dim` finite numbers each.
  std::vector<std::array<float, 3>> required_points(const std::string& key, int dim, std::size_t count = 3);
  /// An [x, y, z] of finite numbers that fit a float, or nullopt when absent.
  std::optional<std::array<float, 3>> optional_triple(const std::string& key);
  /// A nested object, or nullopt when absent.
  std::optional<JsonObject> optional_object(const std::string& key);
  /// The value of `key` as raw JSON (marks it used), or nullptr when absent.
  const nlohmann::json* optional_raw(const std::string& key);

  /// "path.key" for messages.
  std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& where() const { return where_; }
  /// Throws naming the first key that no accessor asked for.
  void finish() const;

 private:
  const nlohmann::json& get(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

  const nlohmann::json& json_;
  std::string where_, path_;
  std::set<std::string> used_;
};

}  // namespace airbrush
