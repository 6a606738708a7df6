// EnumNames: one table of names for an enum whose values run 0..N-1, and what every such enum needs from it:
// the name of a value, the value of a name, and one error style for a name that is none of them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "airbrush/core/error.h"

namespace airbrush {

template <class Enum, std::size_t N>
class EnumNames {
 public:
  /// `what` is what the values are ("line method"), for errors; names[i] is value i's name. The names are
  /// string literals (so c_name and c_names can hand out C strings).
  constexpr EnumNames(std::string_view what, std::array<std::string_view, N> names)
      : what_(what), names_(names) {}

  /// The name of `value` ("" for a value outside the enum's range).
  constexpr std::string_view name(Enum value) const {
    const auto i = static_cast<std::size_t>(value);
    return i < N ? names_[i] : std::string_view("");
  }
  /// name(value) as a C string.
  constexpr const char* c_name(Enum value) const { return name(value).data(); }
  /// Every name as a C string, in value order: for C interfaces such as a combo box.
  constexpr std::array<const char*, N> c_names() const {
    std::array<const char*, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = names_[i].data();
    return out;
  }
  /// The value named `name`, if any (exact match).
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (std::size_t i = 0; i < N; ++i)
      if (names_[i] == name) return static_cast<Enum>(i);
    return std::nullopt;
  }
  /// The value named `name`, or an Error naming `where`: "unknown line method 'x' (use cpu, stencil or
  /// strokes)", with the name cut to a printable line.
  Enum parse(std::string_view name, const std::string& where) const {
    if (const auto value = find(name)) return *value;
    throw Error(where, "unknown " + std::string(what_) + " '" + printable_line(name, 40) + "' (use " +
                           choices() + ")");
  }
  /// "a, b or c".
  std::string choices() const {
    std::string out;
    for (std::size_t i = 0; i < N; ++i)
      out += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names_[i]);
    return out;
  }
  static constexpr std::size_t size() { return N; }

 private:
  std::string_view what_;
  std::array<std::string_view, N> names_;
};

}  // namespace airbrush
