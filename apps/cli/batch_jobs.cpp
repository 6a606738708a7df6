#include "batch_jobs.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/read_file.h"
#include "airbrush/look/look.h"
#include "cli_common.h"

namespace airbrush::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxJobsFileBytes = std::size_t{64} << 20;

/// Keys naming files, resolved against the jobs file's folder when relative.
bool is_path_key(const std::string& key) {
  return key == "mesh" || key == "look" || key == "matcap" || key == "out" || key == "output";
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

bool is_mesh_file(const fs::path& p) {
  return file_kind(p.string()) == FileKind::mesh;
}

/// `to` relative to `from_dir` when it lies inside it (so the folder can move as a whole), else absolute.
std::string relative_to(const fs::path& to, const fs::path& from_dir) {
  const fs::path abs_to = fs::weakly_canonical(fs::absolute(to));
  const fs::path rel = abs_to.lexically_relative(fs::weakly_canonical(fs::absolute(from_dir)));
  return rel.empty() || *rel.begin() == ".." ? abs_to.string() : rel.string();
}

}  // namespace

std::vector<JobLine> read_job_lines(const std::string& path) {
  std::istringstream in(read_file_bytes(path, "a jobs file (JSON lines)", kMaxJobsFileBytes));
  std::vector<JobLine> jobs;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    jobs.push_back({line, static_cast<int>(jobs.size()), text});
  }
  return jobs;
}

RenderJob parse_job(const std::string& text, const fs::path& base_dir) {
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
  return check_render_job(o);
}

std::vector<std::string> make_job_lines(const MakeJobsOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.folder, ec)) throw Error(o.folder, "not a folder of meshes");
  if (o.turntable < 1 || o.chunk < 1)
    throw Error("--make-jobs", "--turntable and --chunk must be at least 1");
  std::vector<fs::path> meshes;
  for (const auto& entry : fs::directory_iterator(o.folder, ec))
    if (entry.is_regular_file() && is_mesh_file(entry.path())) meshes.push_back(entry.path());
  if (ec) throw Error(o.folder, "cannot list (" + ec.message() + ")");
  if (meshes.empty())
    throw Error(o.folder, "holds no mesh file (.obj, .ply, .off, .stl, .gltf, .glb, or .gz of one)");
  std::sort(meshes.begin(), meshes.end());

  if (!o.look.empty()) load_look(o.look);  // a bad look is reported now, not by every job
  RenderOptions check;
  if (!o.size.empty()) check.view.size = o.size;
  check_render_job(check);

  const fs::path jobs_dir =
      fs::path(o.jobs_path).has_parent_path() ? fs::path(o.jobs_path).parent_path() : ".";
  const fs::path out_dir = o.out_dir.empty() ? jobs_dir / "frames" : fs::path(o.out_dir);
  const auto name_of = [](const fs::path& m) {  // the file's name less any .gz
    std::string name = m.filename().string();
    if (lower_case(name).ends_with(".gz")) name.resize(name.size() - 3);
    return name;
  };
  std::map<std::string, int> stems;
  for (const fs::path& m : meshes) ++stems[lower_case(fs::path(name_of(m)).stem().string())];
  std::vector<std::string> lines;
  for (const fs::path& m : meshes) {
    std::string stem = name_of(m);
    // Two meshes of one name (head.obj, head.ply) keep their extension in the output's name.
    if (stems[lower_case(fs::path(stem).stem().string())] > 1)
      std::replace(stem.begin(), stem.end(), '.', '_');
    else
      stem = fs::path(stem).stem().string();
    const std::string out = relative_to(out_dir / stem / (stem + ".png"), jobs_dir);
    for (int first = 0; first < o.turntable; first += o.chunk) {
      const int last = std::min(first + o.chunk, o.turntable) - 1;
      nlohmann::ordered_json job;
      job["mesh"] = relative_to(m, jobs_dir);
      if (!o.look.empty()) job["look"] = relative_to(o.look, jobs_dir);
      if (!o.size.empty()) job["size"] = o.size;
      job["turntable"] = o.turntable;
      job["frames"] = std::to_string(first) + ":" + std::to_string(last);
      job["out"] = out;
      lines.push_back(job.dump());
    }
  }
  return lines;
}

}  // namespace airbrush::cli
