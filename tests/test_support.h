// Helpers for the test suite: where the shared data and the test outputs are, and running the CLI.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace airbrush::test {

/// Whether this build runs under AddressSanitizer (scripts/build --asan), where a test that only measures
/// quality on large meshes, with no code path of its own, may skip (the Release suite runs it).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderSanitizers = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderSanitizers = true;
#else
inline constexpr bool kUnderSanitizers = false;
#endif
#else
inline constexpr bool kUnderSanitizers = false;
#endif

/// ../shared/data beside the project root, or an empty path when it is absent.
std::filesystem::path shared_data();
/// Every mesh file under ../shared/data/meshes, sorted (none when it is absent).
std::vector<std::filesystem::path> shared_meshes();
/// A fresh folder under the build tree for this test's outputs.
std::filesystem::path output_dir(const std::string& name);

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
/// Runs the airbrush CLI with `args` (shell-quoted by the caller), capturing stdout and stderr; killed after
/// `timeout_s` seconds when that is positive (exit code 124: a hang).
CliResult run_cli(const std::string& args, int timeout_s = 0);
/// Runs the shell command `command` the same way (stdin empty, stdout and stderr captured).
CliResult run_command(const std::string& command, int timeout_s = 0);

/// Writes `text` to `path` (binary), creating folders.
void write_file(const std::filesystem::path& path, const std::string& text);
/// The bytes of the file at `path` ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

/// `p` single-quoted for the shell.
inline std::string q(const std::filesystem::path& p) {
  std::string quoted = "'";  // appended, not concatenated: GCC 12 warns (-Wrestrict) on "'" + s + "'"
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

/// Checks that `save` replaces the file at `path` as a whole rather than writing into it: an old file is put
/// there with a hard link beside it, and after the save the link still reads the old bytes (a save that
/// truncated and rewrote the file in place would have changed them, and a crash midway would have lost
/// them), the path holds new bytes, and no temporary file is left in the folder.
void expect_save_replaces(const std::filesystem::path& path, const std::function<void()>& save);

}  // namespace airbrush::test

/// Skips the test, with a message, when ../shared/data is absent.
#define AIRBRUSH_REQUIRE_SHARED_DATA()                                                     \
  do {                                                                                     \
    if (airbrush::test::shared_data().empty()) GTEST_SKIP() << "../shared/data is absent"; \
  } while (0)
