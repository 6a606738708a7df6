// One line of a jobs file read into render's options: the JSON object's keys as render's long options
// ('_' for '-'), values as on the command line, through the same CLI11 table and rules as `render` itself.
// No GL, no files read: fuzz/fuzz_jobs.cpp runs it over hostile lines.
#pragma once

#include <filesystem>
#include <string>

#include "render_options.h"

namespace airbrush::cli {

/// The options of the job in `text` (a JSON object), relative paths resolved against `base_dir`. Throws
/// Error: not JSON, nested too deep, an unknown key, a value of the wrong type or one the option refuses
/// (WHERE is the key). The options are checked further by check_render_job (render_job.h).
RenderOptions parse_job_options(const std::string& text, const std::filesystem::path& base_dir);

}  // namespace airbrush::cli
