// The command line's value parsers: --size, vectors (--eye, --light, ...), --frames and --shard.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "cli_parse.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 2), size - 2);
  try {
    switch (data[0] % 4) {
      case 0:
        airbrush::cli::parse_size(text);
        break;
      case 1:
        airbrush::cli::parse_vec3(text, "--eye");
        break;
      case 2:
        airbrush::cli::parse_frames(text, data[1]);
        break;
      default:
        airbrush::cli::parse_shard(text);
        break;
    }
  } catch (const airbrush::Error&) {
  }
  return 0;
}
