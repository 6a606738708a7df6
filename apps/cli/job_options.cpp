#include "job_options.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "cli_common.h"

namespace airbrush::cli {
namespace {

namespace fs = std::filesystem;

/// Keys naming files, resolved against the jobs file's folder when relative.
bool is_path_key(const std::string& key) {
  return key == "mesh" || key == "look" || key == "matcap" || key == "camera_path" || key == "sequence" ||
         key == "out" || key == "output";
}

std::string resolve(const std::string& value, const fs::path& base_dir) {
  if (value.empty() || value == "-" || value.rfind("builtin:", 0) == 0) return value;
  const fs::path p(value);
  return p.is_absolute() ? value : (base_dir / p).lexically_normal().string();
}

/// A JSON value as it would be typed on the command line: a list of numbers (a vector, "0,0,-1") or, for the
/// globs of "parts" and "hide", of strings ("joint-*,helper-*") joined by commas.
std::string command_line_value(const std::string& key, const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return v.dump();
  const bool globs = key == "parts" || key == "hide";
  if (v.is_array() && !v.empty() && std::all_of(v.begin(), v.end(), [&](const auto& x) {
        return x.is_number() || (globs && x.is_string());
      })) {
    std::string joined;
    for (const auto& x : v)
      joined += (joined.empty() ? "" : ",") + (x.is_string() ? x.get<std::string>() : x.dump());
    return joined;
  }
  throw Error(key, "expected a string, number or boolean as on the command line, got " + v.dump());
}

}  // namespace

RenderOptions parse_job_options(const std::string& text, const fs::path& base_dir) {
  nlohmann::json j;
  check_json_depth(text,
                   "");  // a hostile line must not recurse the parser (or an error message) off the stack
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error("", "not JSON: syntax error at column " + std::to_string(e.byte));
  } catch (const nlohmann::json::exception&) {
    throw Error("", "not JSON: a number too large to read (such as 1e999)");
  }
  if (!j.is_object())
    throw Error("", "expected a JSON object of render's options, got " + std::string(j.type_name()));

  RenderOptions o;
  CLI::App app("job");
  add_render_options(app, o);
  require_finite_numbers(app);  // the command line's rules, whichever door a value comes in by
  std::vector<std::string> args{"job"};
  std::vector<std::string> meshes;
  for (const auto& [key, value] : j.items()) {
    if (key == "stats" || key == "repeat")
      throw Error(key, "not for batch jobs (batch --stats reports the whole run)");
    if (key == "mesh") {  // a file, or a list of them (one figure)
      if (value.is_array() && !value.empty() &&
          std::all_of(value.begin(), value.end(), [](const auto& m) { return m.is_string(); })) {
        for (const auto& m : value) meshes.push_back(resolve(m.get<std::string>(), base_dir));
        continue;
      }
      if (!value.is_string()) throw Error(key, "expected a mesh file or a list of them, got " + value.dump());
      meshes.push_back(resolve(value.get<std::string>(), base_dir));
      continue;
    }
    std::string v = command_line_value(key, value);
    if (is_path_key(key)) v = resolve(v, base_dir);
    std::string name = key == "out" ? "output" : key;
    std::replace(name.begin(), name.end(), '_', '-');
    const CLI::Option* option = app.get_option_no_throw("--" + name);
    if (key.find('-') != std::string::npos || name == "help" || option == nullptr)
      throw Error(key,
                  "unknown key (keys are render's long options with '_' for '-', and \"mesh\", \"out\")");
    if (value.is_boolean() && option->get_expected_min() != 0)
      throw Error(key, "expected a value as on the command line, got " + value.dump());
    if (option->get_expected_min() == 0 && !value.is_boolean())
      throw Error(key, "a flag: expected true or false, got " + value.dump());
    args.push_back("--" + name + "=" + v);
  }
  if (!j.contains("mesh")) throw Error("mesh", "missing: every job names its mesh (a file or builtin:NAME)");
  if (!j.contains("out") && !j.contains("output")) throw Error("out", "missing: every job names its output");
  args.push_back("--");
  args.insert(args.end(), meshes.begin(), meshes.end());
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    // "--vector-merge: expected ..." is about the job's key "vector_merge": named as the jobs file names it.
    const std::string message = e.what();
    const std::size_t colon = message.find(": ");
    if (message.rfind("--", 0) != 0 || colon == std::string::npos) throw Error("", message);
    std::string key = message.substr(2, colon - 2);
    std::replace(key.begin(), key.end(), '-', '_');
    throw Error::in_field(key == "output" ? "out" : key, message.substr(colon + 2));
  }
  if (o.out == "-") throw Error("out", "a batch job writes files; '-' is not one");
  return o;
}

}  // namespace airbrush::cli
