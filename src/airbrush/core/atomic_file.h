// Atomic file replacement: a user's saved file is either the old one or the complete new one, never half.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace airbrush {

/// Writes `bytes` to `path` through a temporary file in the same folder (".NAME.airbrush-tmp"), flushed, then
/// renamed over `path`. The temporary file is removed should the process get SIGINT or SIGTERM meanwhile
/// (unless the app handles those itself), and a save killed outright leaves only that one name behind,
/// which the next save replaces.
/// Throws Error(path, reason) when the folder is missing or not writable; the old file is then untouched.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// Calls `write(temp_path)`, which must create the file at temp_path, then renames it over `path`. The
/// temporary file is removed if `write` throws.
void replace_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace airbrush
