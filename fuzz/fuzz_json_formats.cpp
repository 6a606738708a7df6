// The strict JSON formats: looks and region specs (the first byte picks which), from text through the same
// depth-checked parser the files go through.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/regions.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const nlohmann::json j = airbrush::parse_json_text(text, "fuzz.json");
    if (data[0] & 1) {
      const airbrush::Look look = airbrush::parse_look(j, "fuzz.json", "/nonexistent");
      airbrush::parse_look(airbrush::to_json(look), "again", "/nonexistent");  // what it writes, it reads
    } else {
      const airbrush::RegionsSpec spec = airbrush::parse_regions_spec(j, "fuzz.json", "/nonexistent");
      airbrush::parse_regions_spec(airbrush::to_json(spec), "again", "/nonexistent");
    }
  } catch (const airbrush::Error&) {
  }
  return 0;
}
