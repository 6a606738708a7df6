// Helpers shared by the airbrush subcommands: option parsing, mesh loading, timing, output.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/geometry/mesh_info.h"
#include "airbrush/geometry/topology.h"
#include "airbrush/look/look.h"
#include "cli_parse.h"

namespace airbrush::cli {

/// Milliseconds since `start`.
double ms_since(std::chrono::steady_clock::time_point start);
/// The median of `values` (which it sorts); 0 for none.
double median(std::vector<double> values);

/// Prints `json` to stdout, the only thing a --json command writes there.
void print_json(const nlohmann::json& json);

/// Adds to every floating-point option of `app` and its subcommands a check that the value is a finite
/// number that fits in a float (CLI11's ranges let NaN through): --fov nan, --crease inf and --rotate 1e39
/// are one-line errors naming the option.
void require_finite_numbers(CLI::App& app);

/// Prints a one-line warning on stderr for each of `look`'s part rules listed in `unmatched` (indices into
/// look.parts) that matches no part of `mesh`: a look is reused across meshes, so this is no error.
/// `look_path` names the look ("" for the default look).
void warn_unmatched_rules(const std::string& look_path, const Look& look,
                          const std::vector<std::size_t>& unmatched, const std::string& mesh);

/// Thrown by a command that has reported its failures itself, line by line: main exits with `code` and prints
/// nothing more.
struct ReportedFailure {
  int code = 2;
};

/// Adds option `name` (storing into `value`) whose --help shows its default value.
template <class T>
CLI::Option* add_defaulted(CLI::App& cmd, const std::string& name, T& value, const std::string& help) {
  return cmd.add_option(name, value, help)->capture_default_str();
}

// Each subcommand registers itself on the app.
void add_info_command(CLI::App& app);
void add_lines_command(CLI::App& app);
void add_envmap_command(CLI::App& app);
void add_look_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_batch_command(CLI::App& app);

}  // namespace airbrush::cli
