#include "airbrush/core/user_folders.h"

#include <cstdlib>

namespace airbrush {
namespace {

std::string xdg_dir(const char* variable, const char* under_home) {
  if (const char* xdg = std::getenv(variable); xdg && *xdg) return std::string(xdg) + "/airbrush";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : "/tmp") + "/" + under_home + "/airbrush";
}

}  // namespace

std::string user_config_dir() {
  return xdg_dir("XDG_CONFIG_HOME", ".config");
}
std::string user_cache_dir() {
  return xdg_dir("XDG_CACHE_HOME", ".cache");
}

}  // namespace airbrush
