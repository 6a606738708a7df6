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
#include "job_options.h"

namespace airbrush::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxJobsFileBytes = std::size_t{64} << 20;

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
  return check_render_job(parse_job_options(text, base_dir));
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
