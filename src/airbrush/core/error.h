// airbrush::Error: the one exception type of the library.
//
// It carries "where: what" (a file path, a JSON path, a CLI option) so that apps can print one line and exit,
// and a Kind, so that each front end maps it (an exit code, a Python exception type) without reading the
// message. A failure of the program itself (a GL context that cannot be made) is Kind::internal, which the
// apps map to exit code 1 instead of 2.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace airbrush {

class Error : public std::runtime_error {
 public:
  enum class Kind {
    bad_value,     ///< a value that breaks a rule: a garbage file, an option out of range, an unknown key
    not_found,     ///< a file or folder that is not there
    cannot_read,   ///< a file that is there but cannot be read (permissions, an I/O error)
    cannot_write,  ///< an output that cannot be written
    internal,      ///< the program itself failed (no GL context, an encoder that would not start)
  };

  /// where: the file, JSON path or option at fault; what: the problem, in a few words.
  Error(std::string where, const std::string& what, Kind kind = Kind::bad_value)
      : std::runtime_error(where.empty() ? what : where + ": " + what),
        where_(std::move(where)),
        problem_(what),
        kind_(kind) {}

  /// An error in the request field `key`, named as Python keywords and jobs files name it ("view_dir"); a
  /// front end that spells its options otherwise names it its own way (where_as_option: "--view-dir").
  static Error in_field(const std::string& key, const std::string& what, Kind kind = Kind::bad_value) {
    Error e(key, what, kind);
    e.field_ = true;
    return e;
  }

  const std::string& where() const { return where_; }
  /// Whether where() is a request field's key (in_field).
  bool names_field() const { return field_; }
  /// The message with a field's key spelt as a command-line option ("--view-dir: ..."); other errors as
  /// they are.
  std::string message_as_options() const;
  /// What is wrong, without the where.
  const std::string& problem() const { return problem_; }
  Kind kind() const { return kind_; }
  /// The exit code an app should return for this error: 2 for bad input, 1 for an internal failure.
  int exit_code() const { return kind_ == Kind::internal ? 1 : 2; }
  /// The same error with `prefix` put before its where ("jobs.jsonl:3" before "view_dir"), kind kept.
  Error within(const std::string& prefix) const;

 private:
  std::string where_;
  std::string problem_;
  Kind kind_;
  bool field_ = false;
};

/// `parse(key)`, where a parser that names what it refuses by the `where` it is given (parse_hex_color,
/// an EnumNames' parse) is given the field's key: an Error it throws about the key itself becomes
/// Error::in_field(key), so that each front end spells the key its own way.
template <class Parse>
auto parse_field(const std::string& key, Parse&& parse) -> decltype(parse(key)) {
  try {
    return parse(key);
  } catch (const Error& e) {
    if (e.where() != key || e.names_field()) throw;
    throw Error::in_field(key, e.problem(), e.kind());
  }
}

/// `text` made fit for one line of a terminal: bytes that are not printable ASCII written as \xNN (so binary
/// garbage from a file cannot garble the terminal, and a newline cannot split the line), and anything past
/// `max_chars` cut, with "..." in its place.
std::string printable_line(std::string_view text, std::size_t max_chars = 200);

}  // namespace airbrush
