#include "cli_common.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

#include "airbrush/core/error.h"
#include "airbrush/core/limits.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/look/look.h"

namespace airbrush::cli {

void require_finite_numbers(CLI::App& app) {
  static const CLI::Validator finite(
      [](std::string& text) -> std::string {
        double d = 0;
        const char* first = text.data() + (!text.empty() && text[0] == '+');
        const auto [ptr, ec] = std::from_chars(first, text.data() + text.size(), d);
        if (ec == std::errc() && ptr == text.data() + text.size() && !fits_float(d))
          return "expected a finite number, got '" + text + "'";
        return "";  // anything else is left to the option's own conversion and range
      },
      "");
  for (CLI::Option* option : app.get_options())
    if (option->get_type_name().rfind("FLOAT", 0) == 0) option->check(finite);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) require_finite_numbers(*sub);
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void warn_unmatched_rules(const std::string& look_path, const Look& look,
                          const std::vector<std::size_t>& unmatched, const std::string& mesh) {
  for (std::size_t r : unmatched)
    std::cerr << "airbrush: warning: "
              << printable_line((look_path.empty() ? "the look" : look_path) + ": parts[" +
                                std::to_string(r) + "]: '" + look.parts[r].match + "' matches no part of " +
                                mesh)
              << "\n";
}

void print_json(const nlohmann::json& json) {
  std::cout << json.dump(2) << std::endl;
}

}  // namespace airbrush::cli
