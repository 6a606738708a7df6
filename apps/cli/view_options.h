// The options that frame a view, as `render`, `lines` and each batch job take them: one registration, so
// every command spells and documents them alike, and one conversion to the library's ViewRequest, whose
// checker holds their rules (ranges and all).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "airbrush/lines/view_request.h"

namespace airbrush::cli {

/// The view options as given, before any checking; the defaults are ViewRequest's.
struct ViewOptions {
  std::string size = default_size(), view_dir, eye, target, up, light, framing = "fit";
  bool ortho = false;
  float fov = CameraParams{}.fov_degrees, margin = CameraParams{}.margin;

  /// ViewRequest's default size as WxH.
  static std::string default_size();
};

/// Registers --size, --ortho, --fov, --view-dir, --eye, --target, --up, --margin, --framing and --light on
/// `cmd`.
void add_view_options(CLI::App& cmd, ViewOptions& o);

/// The request the options make, checked (`checked` in view_request.h). Throws Error::in_field naming the
/// option's key ("view_dir"), which the CLI prints as the option ("--view-dir").
ViewRequest view_request(const ViewOptions& o);

}  // namespace airbrush::cli
