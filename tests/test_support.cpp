#include "test_support.h"

#include <sys/wait.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

namespace airbrush::test {

std::filesystem::path shared_data() {
  const std::filesystem::path p(AIRBRUSH_SHARED_DATA);
  return std::filesystem::is_directory(p / "meshes") ? p : std::filesystem::path();
}

std::vector<std::filesystem::path> shared_meshes() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path root = shared_data();
  if (root.empty()) return out;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root / "meshes")) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    for (const std::string ext : {".obj", ".ply", ".ply.gz", ".off", ".stl", ".glb", ".gltf"})
      if (name.size() > ext.size() && name.compare(name.size() - ext.size(), std::string::npos, ext) == 0)
        out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path output_dir(const std::string& name) {
  const auto dir = std::filesystem::path(AIRBRUSH_TEST_OUTPUT) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

static std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CliResult run_cli(const std::string& args, int timeout_s) {
  return run_command("'" + std::string(AIRBRUSH_CLI) + "' " + args, timeout_s);
}

CliResult run_command(const std::string& command, int timeout_s) {
  static int counter = 0;
  const auto dir = std::filesystem::path(AIRBRUSH_TEST_OUTPUT) / "cli";
  std::filesystem::create_directories(dir);
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const auto out = dir / ("out_" + tag), err = dir / ("err_" + tag);
  const std::string limit = timeout_s > 0 ? "timeout -s KILL " + std::to_string(timeout_s) + " " : "";
  const std::string cmd = limit + command + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void expect_save_replaces(const std::filesystem::path& path, const std::function<void()>& save) {
  namespace fs = std::filesystem;
  const fs::path witness = path.parent_path() / (".witness_" + path.filename().string());
  fs::remove(path), fs::remove(witness);
  write_file(path, "old bytes");
  fs::create_hard_link(path, witness);
  save();
  EXPECT_EQ(read_file(witness), "old bytes") << path << " was written in place, not replaced";
  const std::string now = read_file(path);
  EXPECT_FALSE(now.empty()) << path;
  EXPECT_NE(now, "old bytes") << path << " was not saved";
  for (const auto& e : fs::directory_iterator(path.parent_path())) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find("tmp"), std::string::npos) << "a temporary file is left: " << e.path();
  }
  fs::remove(witness);
}

}  // namespace airbrush::test
