// Keywords: a call's keyword arguments taken one by one by name, so that every function spells its options
// as the CLI's keys (view_dir, line_method), checks them by the library's own rules, and answers a
// misspelt one with one line naming it and the nearest right one ("unexpected keyword 'backgroud' (did you
// mean 'background'?)") rather than pybind11's dump of every signature.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/pybind11.h>

#include "airbrush/geometry/mesh_parts.h"
#include "airbrush/lines/view_request.h"

namespace airbrush::python {

namespace py = pybind11;

class Keywords {
 public:
  /// `function` names the call in messages ("strokes"); `allowed` is every keyword it takes. Throws
  /// TypeError for any other.
  Keywords(const py::kwargs& kwargs, const char* function, std::vector<std::string> allowed);

  /// The value of `name`, if given (and not None).
  std::optional<py::object> get(const std::string& name) const;
  /// The value of `name` as a T (a one-line TypeError naming it and the type given otherwise), or fallback.
  template <class T>
  T value(const std::string& name, T fallback) const {
    const auto v = get(name);
    if (!v) return fallback;
    if constexpr (std::is_same_v<T, bool>) {
      if (!py::isinstance<py::bool_>(*v)) throw_type_error(name, *v, "True or False");
    }
    try {
      return v->cast<T>();
    } catch (const py::cast_error&) {
      throw_type_error(name, *v, std::is_same_v<T, std::string> ? "a string" : "a number");
    }
  }

  /// A number that must be finite (and fit a float): a ValueError naming the keyword otherwise.
  std::optional<float> number(const std::string& name) const;
  /// A 3-vector from a sequence of three finite numbers; ValueError naming the keyword otherwise.
  std::optional<glm::vec3> vec3(const std::string& name) const;
  /// Globs from a string ("joint-*,helper-*") or a list of strings.
  std::vector<std::string> globs(const std::string& name) const;

  /// A one-line TypeError: "render(): fov: expected a number, not str".
  [[noreturn]] void throw_type_error(const std::string& name, const py::handle& value,
                                     const std::string& expected) const;

 private:
  py::dict kwargs_;
  std::string function_;
};

/// The view keywords every drawing function takes.
inline const std::vector<std::string> kViewKeywords = {"view_dir", "eye",    "target",  "up",   "ortho",
                                                       "fov",      "margin", "framing", "light"};
/// The parts keywords: parts, hide.
inline const std::vector<std::string> kPartKeywords = {"parts", "hide"};

/// `a` with `b` after it.
std::vector<std::string> joined(std::vector<std::string> a, const std::vector<std::string>& b);

/// The view of a width x height picture from the view keywords, checked by the rules every door shares
/// (`checked`, view_request.h); errors name the keyword.
ViewRequest view_request(int width, int height, const Keywords& k);

/// The parts filter of the parts keywords.
PartFilter part_filter(const Keywords& k);

}  // namespace airbrush::python
