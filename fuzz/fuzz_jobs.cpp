// The jobs file's line parser: a JSON object of render's options read through the same CLI11 table and rules
// as `airbrush render` (job_options.h). No files are read and nothing renders.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "job_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    airbrush::cli::parse_job_options(std::string(reinterpret_cast<const char*>(data), size), "/jobs");
  } catch (const airbrush::Error&) {
  }
  return 0;
}
