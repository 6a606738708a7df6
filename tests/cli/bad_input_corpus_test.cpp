// The bad-input corpus (tests/bad_inputs, made by scripts/make_bad_inputs.py) through the CLI, case by case:
// exit 2 and one line, "airbrush: WHERE: reason", printable and short. Plus the inputs a repository cannot
// hold: devices, a FIFO, a gzip bomb, and hostile command lines.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <zlib.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "../test_support.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;
using test::run_cli;

/// Checks the shape every bad-input error has; `name` must appear in the line when `message` is empty.
void expect_one_line_error(const test::CliResult& r, int code, const std::string& message,
                           const std::string& name, const std::string& what) {
  EXPECT_EQ(r.exit_code, code) << what << "\n" << r.err;
  std::istringstream lines(r.err);
  std::vector<std::string> errors;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("airbrush: batch ", 0) != 0) errors.push_back(line);  // batch's own progress lines
  ASSERT_EQ(errors.size(), 1u) << what << "\n" << r.err;
  const std::string& line = errors[0];
  EXPECT_EQ(line.rfind("airbrush: ", 0), 0u) << what << ": " << line;
  EXPECT_LE(line.size(), 320u) << what;
  for (const char c : line) ASSERT_TRUE(c >= 0x20 && c < 0x7f) << what << ": unescaped byte in " << line;
  if (!message.empty())
    EXPECT_NE(line.find(message), std::string::npos) << what << ": expected '" << message << "' in\n" << line;
  else
    EXPECT_NE(line.find(name), std::string::npos) << what << ": the line names the file: " << line;
  EXPECT_EQ(line.find("internal error"), std::string::npos) << what << ": " << line;
  EXPECT_TRUE(r.out.empty()) << what;
}

TEST(BadInputCorpus, EveryCaseIsAOneLineErrorNamingItsFile) {
  const fs::path corpus = fs::path(AIRBRUSH_SOURCE_DIR) / "tests" / "bad_inputs";
  const fs::path out = test::output_dir("bad_input_corpus");
  std::ifstream manifest(corpus / "MANIFEST.tsv");
  ASSERT_TRUE(manifest) << "tests/bad_inputs/MANIFEST.tsv is missing: run scripts/make_bad_inputs.py";
  int cases = 0;
  for (std::string row; std::getline(manifest, row);) {
    if (row.empty() || row[0] == '#') continue;
    std::vector<std::string> cols;
    std::istringstream fields(row);
    for (std::string col; std::getline(fields, col, '\t');) cols.push_back(col);
    cols.resize(4);
    std::string command = cols[1];
    const std::string file = "'" + (corpus / cols[0]).string() + "'";
    for (std::size_t at; (at = command.find("{}")) != std::string::npos;) command.replace(at, 2, file);
    for (std::size_t at; (at = command.find("{out}")) != std::string::npos;)
      command.replace(at, 5, out.string());
    expect_one_line_error(run_cli(command, 60), std::stoi(cols[2]), cols[3], cols[0], cols[0]);
    ++cases;
  }
  EXPECT_GE(cases, 60);
  for (const auto& e : fs::directory_iterator(out)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(BadInputCorpus, DevicesAndPipesAreRefusedWithoutReading) {
  const fs::path out = test::output_dir("bad_input_devices");
  const fs::path fifo = out / "pipe.obj";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo.string()})
    for (const std::string& command :
         {"info " + path, "envmap sphere " + path + " -o " + (out / "m.png").string(), "look --check " + path,
          "envmap regions " + path + " -o " + (out / "m.png").string()}) {
      expect_one_line_error(run_cli(command, 20), 2, "not a regular file", path, command);
    }
}

TEST(BadInputCorpus, AGzipBombIsStoppedWhileInflating) {
  const fs::path out = test::output_dir("bad_input_bomb");
  const fs::path bomb = out / "bomb.ply.gz";
  {
    // A PLY header, then 1.1 GiB of zeros: a few MB compressed.
    gzFile gz = gzopen(bomb.c_str(), "wb1");
    ASSERT_NE(gz, nullptr);
    const std::string header =
        "ply\nformat binary_little_endian 1.0\nelement vertex 10000000\n"
        "property float x\nproperty float y\nproperty float z\nend_header\n";
    gzwrite(gz, header.data(), static_cast<unsigned>(header.size()));
    const std::vector<char> zeros(1 << 20, 0);
    for (int i = 0; i < 1100; ++i) gzwrite(gz, zeros.data(), static_cast<unsigned>(zeros.size()));
    gzclose(gz);
  }
  EXPECT_LT(fs::file_size(bomb), 16u << 20);
  expect_one_line_error(run_cli("info " + bomb.string(), 60), 2, "gzip bomb", "bomb.ply.gz", "bomb");
}

TEST(BadInputCorpus, AnExrWhoseDataWindowOutgrowsItsFile) {
  const fs::path out = test::output_dir("bad_input_exr");
  ASSERT_EQ(run_cli("envmap palette --preset monk-3 --size 16 -o " + (out / "small.exr").string()).exit_code,
            0);
  std::string bytes;
  {
    std::ifstream in(out / "small.exr", std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  // The header's dataWindow attribute (name, type, size, then four ints): claim 2048x2048 pixels.
  const std::string attribute("dataWindow\0box2i\0", 17);
  const std::size_t at = bytes.find(attribute);
  ASSERT_NE(at, std::string::npos);
  const std::int32_t window[4] = {0, 0, 2047, 2047};
  std::memcpy(bytes.data() + at + attribute.size() + 4, window, sizeof window);
  test::write_file(out / "window.exr", bytes);
  expect_one_line_error(
      run_cli("envmap sphere " + (out / "window.exr").string() + " -o " + (out / "m.png").string(), 60), 2,
      "incomplete", "window.exr", "data window");
}

TEST(BadInputCorpus, HostileCommandLinesAreOneLineErrors) {
  const fs::path out = test::output_dir("bad_input_cli");
  const std::string o = " -o " + (out / "x.png").string();
  const std::string long_token(100000, 'x');  // under the kernel's 128 KiB a single argument
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"render --bogus" + o, "--bogus"},
      {"render --size" + o, "--size"},
      {"render --size 8192x8192" + o, "over the limit"},
      {"render --size 16384x16384" + o, "--size"},
      {"render --size 100000x1" + o, "--size"},
      {"render --fov nan" + o, "--fov: expected a finite number"},
      {"render --margin inf" + o, "--margin"},
      {"render --light 1e39,0,0" + o, "--light"},
      {"lines builtin:cube --eye 1,1,1 --crease nan", "--crease: expected a finite number"},
      {"envmap palette --preset monk-3 --rotate nan" + o, "--rotate: expected a finite number"},
      {"envmap palette --preset monk-3 --rotate inf" + o, "--rotate"},
      {"envmap palette --preset monk-3 --rotate 1e39" + o, "--rotate"},
      {"render --size " + long_token + o, "..."},
      {"info $(printf 'bad\\001\\033[2J.obj')", "\\x01\\x1b"},
      {"frobnicate", "frobnicate: no such command"},
      {"head.obj" + o, "head.obj: no such command"},
      {"envmap palette --preset monk-3 --rim soft --rim-strength 50" + o, "--rim-strength"},
      {"envmap palette --preset monk-3 --rim-width 91" + o, "--rim-width"},
  };
  for (const auto& [command, message] : cases)
    expect_one_line_error(run_cli(command, 60), 2, message, "", command.substr(0, 80));
  EXPECT_TRUE(fs::is_empty(out)) << "nothing written";
}

// JSON nested 100,000 deep (a 200 KB line) in a jobs file and in a look: one line naming the file (and the
// job's line), never a crash. (That the jobs after such a line still render is CliBatch's, with GL.)
TEST(BadInputCorpus, JsonNestedHundredThousandDeepIsOneLineError) {
  const fs::path dir = test::output_dir("bad_input_deep_json");
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  test::write_file(
      dir / "jobs.jsonl",
      "{\"mesh\": \"builtin:cube\", \"size\": \"24x24\", \"out\": \"a.png\", \"x\": " + deep + "}\n");
  const auto batch = run_cli("batch '" + (dir / "jobs.jsonl").string() + "'", 60);
  expect_one_line_error(batch, 2, "jobs.jsonl:1: nested deeper than 64 levels", "", "a deep jobs line");
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  test::write_file(dir / "look.json", "{\"lines\": " + deep + "}");
  expect_one_line_error(run_cli("look --check '" + (dir / "look.json").string() + "'", 60), 2,
                        "nested deeper than 64 levels", "", "a deep look");
}

}  // namespace
}  // namespace airbrush
