#include "keywords.h"

#include "bindings.h"

#include <algorithm>
#include <cmath>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"

namespace airbrush::python {
namespace {

// Edits from a to b (Levenshtein), for suggesting the nearest keyword.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Keywords::Keywords(const py::kwargs& kwargs, const char* function, std::vector<std::string> allowed)
    : kwargs_(kwargs), function_(function) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string nearest;
    std::size_t best = 3;  // at most two edits away to be worth suggesting
    for (const std::string& a : allowed)
      if (const std::size_t d = distance(name, a); d < best) best = d, nearest = a;
    throw py::type_error(function_ + "(): unexpected keyword '" + printable_line(name, 60) + "'" +
                         (nearest.empty() ? "" : " (did you mean '" + nearest + "'?)"));
  }
}

std::optional<py::object> Keywords::get(const std::string& name) const {
  if (!kwargs_.contains(name)) return std::nullopt;
  py::object v = kwargs_[py::str(name)];
  if (v.is_none()) return std::nullopt;
  return v;
}

void Keywords::throw_type_error(const std::string& name, const py::handle& value,
                                const std::string& expected) const {
  throw py::type_error(function_ + "(): " + name + ": expected " + expected + ", not " +
                       std::string(py::str(py::type::handle_of(value).attr("__name__"))));
}

std::optional<float> Keywords::number(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  if (!py::isinstance<py::float_>(*v) && !py::isinstance<py::int_>(*v))
    throw_type_error(name, *v, "a number");
  const double d = v->cast<double>();
  if (!fits_float(d)) throw Error::in_field(name, "expected a finite number");
  return static_cast<float>(d);
}

std::optional<glm::vec3> Keywords::vec3(const std::string& name) const {
  const auto v = get(name);
  if (!v) return std::nullopt;
  return vec3_of(*v, name);
}

std::vector<std::string> Keywords::globs(const std::string& name) const {
  const auto v = get(name);
  if (!v) return {};
  if (py::isinstance<py::str>(*v)) return split_globs(v->cast<std::string>());
  try {
    return v->cast<std::vector<std::string>>();
  } catch (const py::cast_error&) {
    throw_type_error(name, *v, "a glob or a list of globs");
  }
}

ViewRequest view_request(int width, int height, const Keywords& k) {
  ViewRequest r;
  r.width = width, r.height = height;
  CameraParams& c = r.camera;
  c.orthographic = k.value<bool>("ortho", false);
  c.fov_degrees = k.number("fov").value_or(c.fov_degrees);
  c.margin = k.number("margin").value_or(c.margin);
  if (const auto f = k.get("framing")) {
    if (!py::isinstance<py::str>(*f)) k.throw_type_error("framing", *f, "\"fit\" or \"sphere\"");
    c.framing = kFramingNames.parse(f->cast<std::string>(), "framing");
  }
  c.view_dir = k.vec3("view_dir");
  c.eye = k.vec3("eye");
  c.target = k.vec3("target");
  if (const auto up = k.vec3("up")) c.up = *up;
  r.light = k.vec3("light");
  return checked(r);
}

PartFilter part_filter(const Keywords& k) {
  return {k.globs("parts"), k.globs("hide")};
}

}  // namespace airbrush::python
