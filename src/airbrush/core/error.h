// airbrush::Error: the one exception type of the library.
//
// It carries "where: what" (a file path, a JSON path, a CLI option) so that apps can print one line and exit.
// Bad input is Error; a failure of the program itself (a GL context that cannot be made) is Error with
// Kind::internal, which the apps map to exit code 1 instead of 2.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace airbrush {

class Error : public std::runtime_error {
 public:
  enum class Kind { bad_input, internal };

  /// where: the file, JSON path or option at fault; what: the problem, in a few words.
  Error(std::string where, const std::string& what, Kind kind = Kind::bad_input)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        where_(std::move(where)),
        kind_(kind) {}

  const std::string& where() const { return where_; }
  Kind kind() const { return kind_; }
  /// The exit code an app should return for this error: 2 for bad input, 1 for an internal failure.
  int exit_code() const { return kind_ == Kind::bad_input ? 2 : 1; }

 private:
  std::string where_;
  Kind kind_;
};

/// `text` made fit for one line of a terminal: bytes that are not printable ASCII written as \xNN (so binary
/// garbage from a file cannot garble the terminal, and a newline cannot split the line), and anything past
/// `max_chars` cut, with "..." in its place.
std::string printable_line(std::string_view text, std::size_t max_chars = 200);

}  // namespace airbrush
