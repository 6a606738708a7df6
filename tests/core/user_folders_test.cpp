// The user's folders follow the XDG base directory rules.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "airbrush/core/user_folders.h"

namespace airbrush {
namespace {

// Sets an environment variable for one scope, then puts it back as it was.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { old_ ? setenv(name_, old_->c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(UserFolders, FollowXdgThenHome) {
  const ScopedEnv home("HOME", "/home/artist");
  {
    const ScopedEnv config("XDG_CONFIG_HOME", "/etc/xdg-artist"),
        cache("XDG_CACHE_HOME", "/var/cache/artist");
    EXPECT_EQ(user_config_dir(), "/etc/xdg-artist/airbrush");
    EXPECT_EQ(user_cache_dir(), "/var/cache/artist/airbrush");
  }
  const ScopedEnv config("XDG_CONFIG_HOME", ""), cache("XDG_CACHE_HOME", nullptr);  // empty counts as unset
  EXPECT_EQ(user_config_dir(), "/home/artist/.config/airbrush");
  EXPECT_EQ(user_cache_dir(), "/home/artist/.cache/airbrush");
  const ScopedEnv no_home("HOME", nullptr);
  EXPECT_EQ(user_config_dir(), "/tmp/.config/airbrush");
}

}  // namespace
}  // namespace airbrush
