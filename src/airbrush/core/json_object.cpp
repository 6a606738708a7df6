#include "airbrush/core/json_object.h"

#include <cmath>

#include "airbrush/core/error.h"

namespace airbrush {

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
  return v.get<int>();
}

float JsonObject::required_float(const std::string& key) {
  const auto& v = get(key);
  if (!v.is_number()) fail(key, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "expected a finite number");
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
      if (!v[i][k].is_number() || !std::isfinite(v[i][k].get<double>())) fail(at, "expected finite numbers");
      p[k] = v[i][k].get<float>();
    }
    out.push_back(p);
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
