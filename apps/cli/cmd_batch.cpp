// airbrush batch JOBS.jsonl [--shard I/N] [--skip-existing] [--stats]: many render jobs in one process,
// shardable by index for a render farm (Slurm arrays, GNU parallel). Also --make-jobs, which writes a jobs
// file for a folder of meshes.
#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "batch_jobs.h"
#include "cli_common.h"
#include "render_job.h"

namespace airbrush::cli {
namespace {

namespace fs = std::filesystem;

struct BatchOptions {
  std::string jobs, shard = "0/1";
  bool skip_existing = false, stats = false;
  MakeJobsOptions make;
};

/// Makes the folders the job writes into; throws Error naming the output when one cannot be made.
void make_output_folders(const RenderJob& job) {
  const fs::path dir = fs::path(job.options.out).parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw Error(job.options.out, "cannot make its folder (" + ec.message() + ")");
}

// A file as one name, however it is spelt ("out/../a.png", "./a.png"), for telling whether two jobs write
// the same file or a job writes a file it reads.
std::string same_file_key(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path : p.string();
}

// The jobs file's line that first writes each file, over every job of the file (every shard's): so that a job
// which would overwrite another job's output is refused, whichever shard runs it. Unparseable lines write
// nothing.
std::map<std::string, int> first_writers(const std::vector<JobLine>& lines, const fs::path& base_dir) {
  std::map<std::string, int> writers;
  for (const JobLine& l : lines) try {
      for (const std::string& f : parse_job(l.text, base_dir).outputs())
        writers.emplace(same_file_key(f), l.line);
    } catch (const Error&) {
    }
  return writers;
}

// Throws Error when `job` (on line `line`) would write over the jobs file, a file it reads, or a file an
// earlier job of the file writes.
void check_job_outputs(const RenderJob& job, int line, const std::string& jobs_file,
                       const std::map<std::string, int>& writers) {
  std::set<std::string> reads = {same_file_key(jobs_file)};
  for (const std::string& m : job.options.mesh.meshes)
    if (m.rfind("builtin:", 0) != 0) reads.insert(same_file_key(m));
  for (const std::string* input : {&job.options.look, &job.options.matcap, &job.options.camera_path})
    if (!input->empty()) reads.insert(same_file_key(*input));
  for (const std::string& f : job.outputs()) {
    const std::string key = same_file_key(f);
    if (key == same_file_key(jobs_file)) throw Error(f, "the job would write over its own jobs file");
    if (reads.count(key)) throw Error(f, "the job would write over a file it reads");
    if (const auto w = writers.find(key); w != writers.end() && w->second != line)
      throw Error(f, "line " + std::to_string(w->second) + " writes this file too");
  }
}

int run_batch(const BatchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const Shard shard = parse_shard(o.shard);
  const std::vector<JobLine> lines = read_job_lines(o.jobs);
  const fs::path base_dir = fs::path(o.jobs).has_parent_path() ? fs::path(o.jobs).parent_path() : ".";
  std::vector<const JobLine*> mine;
  for (const JobLine& l : lines)
    if (l.index % shard.count == shard.index) mine.push_back(&l);

  const std::map<std::string, int> writers = first_writers(lines, base_dir);
  RenderSession session;
  int done = 0, skipped = 0, failed = 0, frames = 0, exit_code = 0;
  const int total = static_cast<int>(mine.size());
  for (int k = 0; k < total; ++k) {
    const JobLine& l = *mine[static_cast<std::size_t>(k)];
    const std::string where = o.jobs + ":" + std::to_string(l.line);
    const std::string counter =
        "airbrush: batch [" + std::to_string(k + 1) + "/" + std::to_string(total) + "] ";
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const RenderJob job = parse_job(l.text, base_dir);
      check_job_outputs(job, l.line, o.jobs, writers);
      const std::vector<std::string> files = job.outputs();
      const bool all_exist = std::all_of(files.begin(), files.end(), [](const std::string& f) {
        std::error_code ec;
        return fs::is_regular_file(f, ec);
      });
      if (o.skip_existing && all_exist) {
        ++skipped;
        std::cerr << counter << where << ": skipped, its " << files.size() << " file(s) exist\n";
        continue;
      }
      make_output_folders(job);
      const RenderSession::Result r = session.run(job);
      ++done;
      frames += r.frames;
      std::cerr << counter << where << ": wrote " << files.front();
      if (files.size() > 1) std::cerr << " .. " << files.back() << " (" << files.size() << " frames)";
      std::cerr << " in " << static_cast<int>(ms_since(t0)) << " ms\n";
    } catch (const Error& e) {
      ++failed;
      exit_code = std::max(exit_code, e.exit_code() == 1 ? 3 : 2);
      std::cerr << "airbrush: " << printable_line(where + ": " + e.what(), 300) << "\n";
    } catch (const std::bad_alloc&) {
      ++failed;
      exit_code = 3;
      std::cerr << "airbrush: " << where << ": out of memory\n";
    } catch (const std::exception& e) {
      ++failed;
      exit_code = 3;
      std::cerr << "airbrush: " << printable_line(where + ": internal error: " + e.what(), 300) << "\n";
    }
  }
  const double seconds = ms_since(start) / 1000.0;
  std::cerr << "airbrush: batch " << o.jobs << " shard " << shard.index << "/" << shard.count << ": " << total
            << " jobs, " << done << " done, " << skipped << " skipped, " << failed << " failed (" << frames
            << " frames, " << static_cast<int>(seconds + 0.5) << " s)\n";
  if (o.stats)
    print_json({{"jobs", total},
                {"done", done},
                {"skipped", skipped},
                {"failed", failed},
                {"frames", frames},
                {"seconds", seconds},
                {"shard", {shard.index, shard.count}},
                {"jobs_in_file", lines.size()},
                {"meshes_loaded", session.meshes_loaded()},
                {"looks_loaded", session.looks_loaded()},
                {"maps_built", session.maps_built()}});
  return exit_code == 3 ? 1 : exit_code;  // an internal failure outranks bad input
}

void run_make_jobs(const BatchOptions& o) {
  const std::vector<std::string> lines = make_job_lines(o.make);
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const fs::path dir = fs::path(o.make.jobs_path).parent_path();
  std::error_code ec;
  if (!dir.empty()) fs::create_directories(dir, ec);
  write_file_atomically(o.make.jobs_path, text);
  std::cerr << "airbrush: wrote " << o.make.jobs_path << " (" << lines.size() << " jobs)\n";
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* cmd = app.add_subcommand("batch",
                                     "Run many render jobs in one process, one JSON object per line of "
                                     "JOBS.jsonl (keys: render's long options "
                                     "with _ for -, and mesh, out); shardable for render farms");
  cmd->footer(
      "Example line: {\"mesh\": \"builtin:head\", \"look\": \"my.json\", \"size\": \"1024x1280\", "
      "\"turntable\": 36, "
      "\"frames\": \"0:8\", \"out\": \"out/head.png\"}\nRelative paths are taken from the jobs file's "
      "folder; "
      "output folders are made as needed. The exit code is 0 when every job of the shard succeeded, 2 when a "
      "job had bad input, 1 on an internal failure.\nSlurm: scripts/farm/airbrush-array.sbatch. GNU "
      "parallel: "
      "parallel airbrush batch JOBS.jsonl --shard {}/4 --skip-existing ::: 0 1 2 3");
  auto* jobs = cmd->add_option("jobs", o->jobs, "The jobs file (JSON lines)");
  cmd->add_option("--shard", o->shard, "Only the jobs whose 0-based index mod N is I")->capture_default_str();
  cmd->add_flag("--skip-existing", o->skip_existing,
                "Skip jobs whose output files all exist (to re-run a killed shard)");
  cmd->add_flag("--stats", o->stats,
                "Print a JSON summary on stdout: jobs, done, skipped, failed, frames, seconds");
  auto* make = cmd->add_option("--make-jobs", o->make.folder,
                               "Write a jobs file (see -o) for every mesh in FOLDER instead of running one");
  make->excludes(jobs);
  cmd->add_option("--look", o->make.look, "With --make-jobs: the look of every job");
  cmd->add_option("--size", o->make.size, "With --make-jobs: the image size WxH of every job");
  cmd->add_option("--turntable", o->make.turntable, "With --make-jobs: turntable frames per mesh")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--chunk", o->make.chunk, "With --make-jobs: frames per job")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--out-dir", o->make.out_dir,
                  "With --make-jobs: where frames go, OUT_DIR/NAME/NAME_0000.png (default: frames/ beside "
                  "the jobs file)");
  cmd->add_option("-o,--output", o->make.jobs_path,
                  "With --make-jobs: the jobs file to write (default jobs.jsonl)");
  cmd->callback([o, cmd] {
    if (!o->make.folder.empty()) {
      if (o->make.jobs_path.empty()) o->make.jobs_path = "jobs.jsonl";
      return run_make_jobs(*o);
    }
    if (o->jobs.empty()) throw Error("batch", "give a jobs file (JOBS.jsonl), or --make-jobs FOLDER");
    for (const char* only : {"--look", "--size", "--chunk", "--out-dir", "--output"})
      if (cmd->count(only) > 0) throw Error(only, "only with --make-jobs");
    if (cmd->count("--turntable") > 0) throw Error("--turntable", "only with --make-jobs");
    const int code = run_batch(*o);
    if (code != 0) throw ReportedFailure{code};
  });
}

}  // namespace airbrush::cli
