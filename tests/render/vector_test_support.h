// Shared by the tests of `airbrush render -o X.svg / X.pdf`: running the CLI and the tools that read
// its drawings (Python's XML parser through tests/vector/svg_layers.py, librsvg, poppler).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_support.h"

namespace airbrush::test {

namespace fs = std::filesystem;

inline bool have(const std::string& tool) {
  return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0;
}

// Runs a shell command; its stdout, or nullopt when it fails.
inline std::optional<std::string> run(const std::string& command) {
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  return pclose(pipe) == 0 ? std::optional(out) : std::nullopt;
}

inline nlohmann::json svg_layers(const fs::path& svg) {
  const auto out = run("/usr/bin/python3 '" AIRBRUSH_SOURCE_DIR "/tests/vector/svg_layers.py' " + q(svg));
  EXPECT_TRUE(out.has_value()) << svg << " does not parse as XML";
  return out ? nlohmann::json::parse(*out) : nlohmann::json();
}

// A screenshot by headless Chromium of `page` (a file) in a window of w x h, into `shot`: whether it worked.
inline bool chromium_screenshot(const fs::path& page, const fs::path& shot, int w, int h) {
  const std::string chromium =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars "
      "--user-data-dir=" +
      q(shot.parent_path() / "chromium-profile") + " --window-size=" + std::to_string(w) + "," +
      std::to_string(h) + " --screenshot=" + q(shot) + " 'file://" + fs::absolute(page).string() + "'";
  const bool ok = run(chromium).has_value();
  EXPECT_TRUE(ok) << chromium;
  return ok;
}

inline void render(const std::string& args) {
  const CliResult r = run_cli("render " + args, 300);
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
}

inline std::string head_mesh() {
  const fs::path p = shared_data() / "meshes/human/leeperrysmith_head.glb";
  return shared_data().empty() || !fs::exists(p) ? "" : p.string();
}

}  // namespace airbrush::test
