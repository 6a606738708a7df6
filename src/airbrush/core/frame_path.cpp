#include "airbrush/core/frame_path.h"

#include <cstdio>
#include <filesystem>

namespace airbrush {

std::string frame_path(const std::string& out, int i) {
  const std::filesystem::path p(out);
  char index[16];
  std::snprintf(index, sizeof index, "_%04d", i);
  return (p.parent_path() / (p.stem().string() + index + p.extension().string())).string();
}

}  // namespace airbrush
