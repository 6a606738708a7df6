// Saves never lose the old file and leave no temporary files: a writer that fails, SIGTERM or SIGINT during a
// save, and SIGKILL during saves (at most one temporary name, replaced by the next save).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <sstream>

#include "../test_support.h"
#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"

namespace airbrush {
namespace {

namespace fs = std::filesystem;

using test::read_file;

int temp_files_in(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().find("tmp") != std::string::npos;
  return n;
}

/// Forks a child that saves `path`, writing half of the new bytes to the temporary file, then raising
/// `signal` mid-save. Returns the signal that ended the child.
int save_killed_by(const fs::path& path, int signal) {
  const pid_t child = fork();
  if (child == 0) {
    std::signal(signal, SIG_DFL);  // as in a shell's foreground job, whatever the test runner inherited
    replace_file_atomically(path.string(), [&](const std::string& temp) {
      std::ofstream(temp, std::ios::binary) << "half of the new";
      std::raise(signal);
    });
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
}

TEST(AtomicFile, AFailedWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path dir = test::output_dir("atomic_fail");
  write_file_atomically((dir / "look.json").string(), "old");
  EXPECT_THROW(replace_file_atomically((dir / "look.json").string(),
                                       [](const std::string& temp) {
                                         std::ofstream(temp) << "partial";
                                         throw Error(temp, "disk full");
                                       }),
               Error);
  EXPECT_EQ(read_file(dir / "look.json"), "old");
  EXPECT_EQ(temp_files_in(dir), 0);
  write_file_atomically((dir / "look.json").string(), "new");
  EXPECT_EQ(read_file(dir / "look.json"), "new");
  EXPECT_EQ(temp_files_in(dir), 0);
}

TEST(AtomicFile, InterruptedSavesRemoveTheirTemporary) {
  const fs::path dir = test::output_dir("atomic_signal");
  write_file_atomically((dir / "map.png").string(), "old");
  for (const int sig : {SIGTERM, SIGINT}) {
    EXPECT_EQ(save_killed_by(dir / "map.png", sig), sig) << "the signal still ends the process";
    EXPECT_EQ(read_file(dir / "map.png"), "old");
    EXPECT_EQ(temp_files_in(dir), 0) << "signal " << sig;
  }
}

TEST(AtomicFile, KilledSavesLeaveAtMostOneTemporaryThatTheNextSaveReplaces) {
  const fs::path dir = test::output_dir("atomic_kill");
  write_file_atomically((dir / "portrait.png").string(), "old");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(save_killed_by(dir / "portrait.png", SIGKILL), SIGKILL);
  EXPECT_EQ(read_file(dir / "portrait.png"), "old");
  EXPECT_LE(temp_files_in(dir), 1) << "no pile of temporaries";
  write_file_atomically((dir / "portrait.png").string(), "new");
  EXPECT_EQ(read_file(dir / "portrait.png"), "new");
  EXPECT_EQ(temp_files_in(dir), 0);
}

}  // namespace
}  // namespace airbrush
