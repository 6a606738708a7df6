// The user's folders for airbrush's own files, by the XDG base directory rules.
#pragma once

#include <string>

namespace airbrush {

/// $XDG_CONFIG_HOME/airbrush, or ~/.config/airbrush (settings such as the studio's recent files).
std::string user_config_dir();
/// $XDG_CACHE_HOME/airbrush, or ~/.cache/airbrush (what can be lost, such as the studio's recovery file).
/// Without a HOME either falls back to /tmp. Neither is created here.
std::string user_cache_dir();

}  // namespace airbrush
