// airbrush render --frames and airbrush batch, as a farm runs them: shards, skipping, bad lines, make-jobs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../../part_meshes.h"
#include "../../test_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::q;
using test::run_cli;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int lines_in(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

/// The six frames of a small turntable of the cube, rendered in one process (lines and all). In a folder of
/// the test's own: CTest runs the tests of this file side by side, each in its own process.
const fs::path& reference_turntable() {
  static const fs::path dir = [] {
    const fs::path d = test::output_dir(std::string("batch_reference_") +
                                        testing::UnitTest::GetInstance()->current_test_info()->name());
    const auto r = run_cli("render builtin:cube --size 40x48 --turntable 6 -o " + q(d / "cube.png"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

std::string frame(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "cube_%04d.png", i);
  return name;
}

TEST(CliFrames, RendersOnlyTheRangeByteForByte) {
  const fs::path dir = test::output_dir("frames_range");
  const auto r =
      run_cli("render builtin:cube --size 40x48 --turntable 6 --frames 2:4 -o " + q(dir / "cube.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 6; ++i) {
    ASSERT_EQ(fs::exists(dir / frame(i)), i >= 2 && i <= 4) << frame(i);
    if (i >= 2 && i <= 4) {
      EXPECT_EQ(bytes_of(dir / frame(i)), bytes_of(reference_turntable() / frame(i))) << i;
    }
  }
  // One frame alone, the last one.
  ASSERT_EQ(run_cli("render builtin:cube --size 40x48 --turntable 6 --frames 5 -o " + q(dir / "cube.png"))
                .exit_code,
            0);
  EXPECT_EQ(bytes_of(dir / frame(5)), bytes_of(reference_turntable() / frame(5)));
}

TEST(CliFrames, EdgeCasesAreOneLineErrors) {
  const fs::path dir = test::output_dir("frames_edges");
  const std::string out = " -o " + q(dir / "x.png");
  for (const auto& [args, reason] : std::vector<std::pair<std::string, std::string>>{
           {"--turntable 6 --frames 4:2", "after the last"},
           {"--turntable 6 --frames 0:6", "past the sequence's last frame 5"},
           {"--turntable 6 --frames 6", "past the sequence's last frame 5"},
           {"--turntable 1 --frames 0:1", "past the sequence's last frame 0"},
           {"--turntable 6 --frames -1:2", "expected A:B"},
           {"--turntable 6 --frames 1:x", "expected A:B"},
           {"--turntable 6 --frames :", "expected A:B"},
           {"--frames 0:0", "needs a sequence"}}) {
    const auto r = run_cli("render builtin:cube --size 16x16 " + args + out);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines_in(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("airbrush: --frames: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_empty(dir)) << "nothing is written for a bad range";
  // N = 1: the only frame is 0, named as the one-frame turntable names it.
  const auto one = run_cli("render builtin:cube --size 16x16 --turntable 1 --frames 0:0" + out);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir / "x_0000.png"));
}

/// Writes a jobs file: the cube's six frames in three jobs, with relative outputs.
fs::path write_cube_jobs(const fs::path& dir) {
  std::string text;
  for (int first = 0; first < 6; first += 2)
    text += R"({"mesh": "builtin:cube", "size": "40x48", "turntable": 6, "frames": ")" +
            std::to_string(first) + ":" + std::to_string(first + 1) + R"(", "out": "out/cube.png"})" + "\n";
  test::write_file(dir / "jobs.jsonl", text);
  return dir / "jobs.jsonl";
}

TEST(CliBatch, ShardsTogetherEqualTheSingleRun) {
  const fs::path dir = test::output_dir("batch_shards");
  const fs::path jobs = write_cube_jobs(dir);
  int done = 0;
  for (const char* shard : {"0/2", "1/2"}) {
    const auto r = run_cli("batch " + q(jobs) + " --shard " + shard + " --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["jobs"].get<int>(), shard[0] == '0' ? 2 : 1) << "jobs 0 and 2, then job 1";
    EXPECT_EQ(j["failed"].get<int>(), 0);
    EXPECT_GE(j["seconds"].get<double>(), 0.0);
    done += j["done"].get<int>();
    EXPECT_NE(r.err.find("airbrush: batch [1/"), std::string::npos) << "progress on stderr: " << r.err;
  }
  EXPECT_EQ(done, 3);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(bytes_of(dir / "out" / frame(i)), bytes_of(reference_turntable() / frame(i)))
        << "relative to the jobs file's folder, frame " << i;
}

TEST(CliBatch, SkipExistingRerunsOnlyWhatIsMissing) {
  const fs::path dir = test::output_dir("batch_skip");
  const fs::path jobs = write_cube_jobs(dir);
  ASSERT_EQ(run_cli("batch " + q(jobs)).exit_code, 0);
  const auto before = fs::last_write_time(dir / "out" / frame(0));
  fs::remove(dir / "out" / frame(3));
  const auto r = run_cli("batch " + q(jobs) + " --skip-existing --stats");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["skipped"].get<int>(), 2);
  EXPECT_EQ(j["done"].get<int>(), 1) << "the job whose frame 3 was gone";
  EXPECT_EQ(j["frames"].get<int>(), 2);
  EXPECT_EQ(j["meshes_loaded"].get<int>(), 1);
  EXPECT_EQ(fs::last_write_time(dir / "out" / frame(0)), before) << "a skipped job's frames are left alone";
  EXPECT_EQ(bytes_of(dir / "out" / frame(3)), bytes_of(reference_turntable() / frame(3)));
  // Without the flag every job runs again, the mesh, look and map loaded once for all three.
  const auto all = nlohmann::json::parse(run_cli("batch " + q(jobs) + " --stats").out);
  EXPECT_EQ(all["done"].get<int>(), 3);
  EXPECT_EQ(all["meshes_loaded"].get<int>(), 1);
  EXPECT_EQ(all["looks_loaded"].get<int>(), 1);
  EXPECT_EQ(all["maps_built"].get<int>(), 1);
}

TEST(CliBatch, BadLinesAreReportedAndTheOthersGoOn) {
  const fs::path dir = test::output_dir("batch_bad");
  test::write_file(dir / "a_file", "x");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"{not json", "not JSON"},
      {R"({"mesh": "builtin:cube", "sise": "40x48", "out": "o.png"})", "sise: unknown key"},
      {R"({"mesh": "builtin:cube", "view-dir": "1,0,0", "out": "o.png"})", "view-dir: unknown key"},
      {R"({"size": "40x48", "out": "o.png"})", "mesh: missing"},
      {R"({"mesh": "builtin:cube"})", "out: missing"},
      {R"({"mesh": "no_such_mesh.obj", "out": "o.png"})", "no_such_mesh.obj"},
      {R"({"mesh": "builtin:cube", "out": "a_file/o.png"})", "cannot make its folder"},
      {R"({"mesh": "builtin:cube", "out": "o.txt"})", "unsupported output format"},
      {R"({"mesh": "builtin:cube", "ortho": 1, "out": "o.png"})", "ortho: a flag"},
      {R"({"mesh": "builtin:cube", "fov": true, "out": "o.png"})", "fov: expected a value"},
      {R"({"mesh": "builtin:cube", "fov": 500, "out": "o.png"})", ": fov: must be from 1 to 170"},
      {R"({"mesh": "builtin:cube", "fov": "nan", "out": "o.png"})", ": fov: expected a finite number"},
      {R"({"mesh": "builtin:cube", "margin": "nan", "out": "o.png"})", ": margin: expected a finite number"},
      {R"({"mesh": "builtin:cube", "view_dir": [0, 0, 0], "out": "o.png"})", ": view_dir: must not be zero"},
      {R"({"mesh": "builtin:cube", "repeat": 3, "out": "o.png"})", "repeat: not for batch jobs"},
      {R"({"mesh": "builtin:cube", "size": {"w": 4}, "out": "o.png"})", "size: expected a string"},
      {R"({"mesh": "builtin:cube", "turntable": 4, "frames": "3:9", "out": "o.png"})", ": frames: frame 9"},
      {R"([1, 2])", "expected a JSON object"},
  };
  std::string text = R"({"mesh": "builtin:cube", "size": "40x48", "out": "first.png"})"
                     "\n\n";
  for (const auto& b : bad) text += b.first + "\n";
  text += R"({"mesh": "builtin:cube", "size": "40x48", "out": "last.png"})"
          "\n";
  test::write_file(dir / "jobs.jsonl", text);

  const auto r = run_cli("batch " + q(dir / "jobs.jsonl") + " --stats");
  EXPECT_EQ(r.exit_code, 2) << "bad input in some jobs";
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["done"].get<int>(), 2);
  EXPECT_EQ(j["failed"].get<int>(), static_cast<int>(bad.size()));
  EXPECT_TRUE(fs::exists(dir / "first.png") && fs::exists(dir / "last.png")) << "the good jobs ran";
  std::istringstream err(r.err);
  std::string line;
  std::vector<std::string> errors;
  while (std::getline(err, line))
    if (line.find("batch [") == std::string::npos &&
        line.find("batch " + (dir / "jobs.jsonl").string()) == std::string::npos)
      errors.push_back(line);
  ASSERT_EQ(errors.size(), bad.size()) << r.err;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    const std::string where =
        "airbrush: " + (dir / "jobs.jsonl").string() + ":" + std::to_string(k + 3) + ": ";
    EXPECT_EQ(errors[k].rfind(where, 0), 0u) << "names the file and line: " << errors[k];
    EXPECT_NE(errors[k].find(bad[k].second), std::string::npos) << bad[k].first << "\n" << errors[k];
  }
}

// A job chooses parts as render does: "parts" and "hide" (globs, a string or a list), several meshes as a
// list; each job's picture is byte for byte the command line's, and a glob that matches nothing fails that
// job alone, naming the key.
TEST(CliBatch, JobsChooseAndCombinePartsAsTheCommandLineDoes) {
  const fs::path dir = test::output_dir("batch_parts");
  test::write_file(dir / "spheres.obj", test::two_spheres_obj(16));
  test::write_file(
      dir / "jobs.jsonl",
      "{\"mesh\": \"spheres.obj\", \"hide\": \"right\", \"size\": \"64x48\", \"out\": \"hide.png\"}\n"
      "{\"mesh\": \"spheres.obj\", \"parts\": [\"Blue\"], \"size\": \"64x48\", \"out\": \"parts.png\"}\n"
      "{\"mesh\": [\"spheres.obj\", \"builtin:cube\"], \"hide\": \"spheres/left\", \"size\": \"64x48\", "
      "\"out\": \"two.png\"}\n"
      "{\"mesh\": \"spheres.obj\", \"hide\": \"rihgt\", \"size\": \"64x48\", \"out\": \"bad.png\"}\n");
  const auto r = run_cli("batch " + q(dir / "jobs.jsonl"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("jobs.jsonl:4: hide: 'rihgt' matches no part"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  const std::string mesh = q(dir / "spheres.obj");
  for (const auto& [out, options] : std::vector<std::pair<std::string, std::string>>{
           {"hide.png", mesh + " --hide right"},
           {"parts.png", mesh + " --parts Blue"},
           {"two.png", mesh + " builtin:cube --hide spheres/left"}}) {
    const auto cli = run_cli("render " + options + " --size 64x48 -o " + q(dir / ("cli_" + out)));
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    EXPECT_TRUE(bytes_of(dir / out) == bytes_of(dir / ("cli_" + out))) << out;
  }
  EXPECT_FALSE(bytes_of(dir / "hide.png") == bytes_of(dir / "parts.png")) << "left kept, then right kept";
}

// A job never writes over its jobs file, a file it reads, or a file another line of the file writes (the
// error names both lines); the other jobs go on.
TEST(CliBatch, AJobWritesOverNoInputAndNoOtherJobsOutput) {
  const fs::path dir = test::output_dir("batch_overwrites");
  const auto r = run_cli("render builtin:sphere --size 16x16 -o " + q(dir / "matcap.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string matcap = test::read_file(dir / "matcap.png");
  const std::string jobs =
      "{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"a.png\"}\n"
      "{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"sub/../a.png\"}\n"
      "{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"jobs.png\"}\n"
      "{\"mesh\": \"builtin:cube\", \"matcap\": \"matcap.png\", \"size\": \"24x24\", \"out\": "
      "\"matcap.png\"}\n"
      "{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"b.png\"}\n";
  test::write_file(dir / "jobs.png", jobs);  // a jobs file whose name an output could take
  const auto b = run_cli("batch " + q(dir / "jobs.png"));
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("jobs.png:2: " + (dir / "sub/../a.png").lexically_normal().string() +
                       ": line 1 writes this file too"),
            std::string::npos)
      << b.err;
  EXPECT_NE(b.err.find("jobs.png:3: "), std::string::npos);
  EXPECT_NE(b.err.find("would write over its own jobs file"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("jobs.png:4: "), std::string::npos);
  EXPECT_NE(b.err.find("would write over a file it reads"), std::string::npos) << b.err;
  EXPECT_EQ(test::read_file(dir / "jobs.png"), jobs) << "the jobs file is untouched";
  EXPECT_EQ(test::read_file(dir / "matcap.png"), matcap) << "the input is untouched";
  EXPECT_TRUE(fs::exists(dir / "a.png"));
  EXPECT_TRUE(fs::exists(dir / "b.png")) << "the other jobs go on";
}

// A line nested 100,000 deep fails alone: the shard goes on to the next job.
TEST(CliBatch, ADeeplyNestedLineFailsAloneAndTheNextJobRenders) {
  const fs::path dir = test::output_dir("batch_deep_line");
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  test::write_file(dir / "jobs.jsonl",
                   "{\"mesh\": \"builtin:cube\", \"out\": \"a.png\", \"x\": " + deep +
                       "}\n{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"b.png\"}\n");
  const auto r = run_cli("batch " + q(dir / "jobs.jsonl"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("jobs.jsonl:1: nested deeper than 64 levels"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "b.png")) << r.err;
}

TEST(CliBatch, BadCommandLinesAreOneLineErrors) {
  const fs::path dir = test::output_dir("batch_args");
  const fs::path jobs = write_cube_jobs(dir);
  for (const std::string& args :
       {"batch " + q(jobs) + " --shard 2/2", "batch " + q(jobs) + " --shard x",
        "batch " + q(jobs) + " --shard 1/0", "batch " + q(dir / "none.jsonl"), "batch " + q(dir),
        std::string("batch"), "batch " + q(jobs) + " --chunk 3"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(lines_in(r.err), 1) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing rendered";
  const auto help = run_cli("batch --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* word :
       {"--shard", "--skip-existing", "--stats", "--make-jobs", "--chunk", "airbrush-array.sbatch"})
    EXPECT_NE(help.out.find(word), std::string::npos) << word;
}

TEST(CliBatch, MakeJobsCoversEveryMeshAndFrame) {
  const fs::path dir = test::output_dir("batch_make");
  const std::string tetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  test::write_file(dir / "meshes" / "b_tetra.obj", tetra);
  test::write_file(dir / "meshes" / "a_tetra.obj", tetra);
  test::write_file(dir / "meshes" / "notes.txt", "not a mesh");
  ASSERT_EQ(run_cli("look --default -o " + q(dir / "look.json")).exit_code, 0);
  const auto r = run_cli("batch --make-jobs " + q(dir / "meshes") + " --look " + q(dir / "look.json") +
                         " --turntable 5 --chunk 2 --size 32x32 -o " + q(dir / "farm" / "jobs.jsonl"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "farm" / "jobs.jsonl");
  std::vector<nlohmann::json> jobs;
  for (std::string line; std::getline(in, line);) jobs.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(jobs.size(), 6u) << "three jobs of at most two frames for each of two meshes";
  EXPECT_EQ(jobs[0]["frames"], "0:1");
  EXPECT_EQ(jobs[2]["frames"], "4:4");
  EXPECT_EQ(jobs[0]["out"], "frames/a_tetra/a_tetra.png") << "relative to the jobs file";
  EXPECT_EQ(jobs[3]["mesh"], (fs::weakly_canonical(dir / "meshes" / "b_tetra.obj")).string())
      << "outside its folder: absolute";
  EXPECT_EQ(jobs[0]["turntable"], 5);

  const auto run = run_cli("batch " + q(dir / "farm" / "jobs.jsonl") + " --stats");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto stats = nlohmann::json::parse(run.out);
  EXPECT_EQ(stats["frames"].get<int>(), 10);
  EXPECT_EQ(stats["meshes_loaded"].get<int>(), 2) << "each mesh once, for its three consecutive jobs";
  EXPECT_EQ(stats["looks_loaded"].get<int>(), 1);
  for (const char* name : {"a_tetra", "b_tetra"})
    for (int i = 0; i < 5; ++i) {
      char file[64];
      std::snprintf(file, sizeof file, "%s_%04d.png", name, i);
      EXPECT_TRUE(fs::exists(dir / "farm" / "frames" / name / file)) << file;
    }
  // No meshes, a bad look, or bad numbers: one line, exit 2, no jobs file.
  for (const std::string& args :
       {"batch --make-jobs " + q(dir / "farm" / "frames"),
        "batch --make-jobs " + q(dir / "meshes") + " --chunk 0",
        "batch --make-jobs " + q(dir / "meshes") + " --turntable 0",
        "batch --make-jobs " + q(dir / "meshes") + " --size 0x10",
        "batch --make-jobs " + q(dir / "meshes") + " --look " + q(dir / "meshes/notes.txt")}) {
    const auto bad = run_cli(args + " -o " + q(dir / "bad.jsonl"));
    EXPECT_EQ(bad.exit_code, 2) << args;
    EXPECT_EQ(lines_in(bad.err), 1) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "bad.jsonl"));
  }
}

}  // namespace
}  // namespace airbrush
