// Deep nesting through every JSON reader: looks, region specs and jobs lines. Random mutation seldom builds a
// value 100,000 levels deep, so the input describes one: byte 0 picks the reader, bytes 1-2 a repeat count
// (up to 131071 with byte 0's top bit), and the rest splits at its first 0xff byte into an opening and a
// closing piece: the text is prefix + opening * count + closing * count, where the prefix puts the value
// where that reader reads it (a look's "lines", a spec's "regions", a job's extra key). No reader may recurse
// in proportion to the depth, in parsing or in building its error message.
#include <cstdint>
#include <string>

#include "airbrush/core/error.h"
#include "airbrush/core/json_object.h"
#include "airbrush/look/look.h"
#include "airbrush/shading/regions.h"
#include "job_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  const int reader = data[0] % 3;
  const std::size_t count = ((data[0] & 0x80u) << 9 | data[1] << 8 | data[2]) & 0x1ffffu;
  const std::string rest(reinterpret_cast<const char*>(data + 3), size - 3);
  const std::size_t split = rest.find('\xff');
  const std::string open = rest.substr(0, split),
                    close = split == std::string::npos ? "" : rest.substr(split + 1);
  if ((open.size() + close.size()) * count > (1u << 20)) return 0;  // at most 1 MB of text
  static const char* const prefixes[] = {"{\"lines\": ", "{\"version\": 1, \"art\": \"a.png\", \"regions\": ",
                                         "{\"mesh\": \"builtin:cube\", \"out\": \"o.png\", \"size\": "};
  std::string text = prefixes[reader];
  text.reserve(text.size() + (open.size() + close.size()) * count + 1);
  for (std::size_t i = 0; i < count; ++i) text += open;
  for (std::size_t i = 0; i < count; ++i) text += close;
  text += '}';
  try {
    if (reader == 2) {
      airbrush::cli::parse_job_options(text, "/nonexistent");
    } else {
      const nlohmann::json j = airbrush::parse_json_text(text, "fuzz.json");
      if (reader == 0)
        airbrush::parse_look(j, "fuzz.json", "/nonexistent");
      else
        airbrush::parse_regions_spec(j, "fuzz.json", "/nonexistent");
    }
  } catch (const airbrush::Error&) {
  }
  return 0;
}
