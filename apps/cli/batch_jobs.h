// Batch jobs files (JOBS.jsonl): one render job per line, as a JSON object whose keys are render's long
// options with '_' for '-' (and "mesh", "out"), values as on the command line. Relative paths are taken from
// the jobs file's folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render_job.h"

namespace airbrush::cli {

/// One line of a jobs file that holds a job (blank lines hold none).
struct JobLine {
  int line = 0;      ///< 1-based line number in the file
  int index = 0;     ///< 0-based index among the file's jobs, for sharding
  std::string text;  ///< the line as written
};

/// The jobs of a jobs file, in order. Throws Error naming the file when it cannot be read.
std::vector<JobLine> read_job_lines(const std::string& path);

/// Parses one job: the JSON object in `text`, its relative paths resolved against `base_dir`, then every
/// option checked as `render` checks it. Throws Error (WHERE is the key or option at fault).
RenderJob parse_job(const std::string& text, const std::filesystem::path& base_dir);

/// What `batch --make-jobs` writes: a job per chunk of frames of each mesh's turntable.
struct MakeJobsOptions {
  std::string folder;     ///< the meshes: every mesh file directly in it, by name
  std::string look;       ///< one look for all (empty: the default look)
  std::string size;       ///< WxH (empty: render's default)
  int turntable = 36;     ///< frames per mesh
  int chunk = 6;          ///< frames per job
  std::string out_dir;    ///< where the frames go: OUT_DIR/STEM/STEM_0000.png (default: frames/)
  std::string jobs_path;  ///< the jobs file written; paths in it are relative to its folder
};

/// The jobs file's lines for `o`. Throws Error when the folder holds no mesh.
std::vector<std::string> make_job_lines(const MakeJobsOptions& o);

}  // namespace airbrush::cli
