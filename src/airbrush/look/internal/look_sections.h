// The sections of a look file, read and written one at a time: parse_look reads a look's own "shading" and
// "lines" with them, and each part rule's overrides (look "parts") with the very same readers, over the
// look the rule starts from, so a rule takes the same keys and values as the look and changes only what it
// names. Internal to the look module.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "airbrush/core/json_object.h"
#include "airbrush/look/look.h"

namespace airbrush::detail {

/// Reads the "shading" object `s` (its path in `s`'s messages) over `look`: the source, map size and
/// parameterization, the palette (and the version 1 light inside it), the image or regions source (relative
/// paths resolved against `base_dir`), the rim, blur, rotation and recolor. Throws Error naming the path.
void read_shading(JsonObject& s, Look& look, const std::string& base_dir);

/// Reads the "lines" object `l` over `look`, as a look of `version` has them (version 1: no stroke keys); a
/// texture's relative path resolved against `base_dir`.
void read_lines(JsonObject& l, Look& look, int version, const std::string& base_dir = "");

/// The number `key` of `o`, from `lo` to `hi`, or `fallback` when absent; throws Error naming the path.
float read_range(JsonObject& o, const std::string& key, float fallback, float lo, float hi);

/// The look's "shading" and "lines" objects, every key written.
nlohmann::json shading_json(const Look& look);
nlohmann::json lines_json(const Look& look);
/// Reads the look's "depth_cue" (an object, or null for none) from `root` over `look`.
void read_depth_cue(JsonObject& root, Look& look);
nlohmann::json depth_cue_json(const DepthCue& cue);

/// A JSON object's keys that name files (a shading's image path and regions spec) resolved against
/// `base_dir`, so that a part rule's overrides can be stored apart from the file they came from.
nlohmann::json with_resolved_paths(nlohmann::json shading, const std::string& base_dir);
/// The same for a "lines" object: its texture's path, unless a built-in pattern's name.
nlohmann::json with_resolved_line_paths(nlohmann::json lines, const std::string& base_dir);

}  // namespace airbrush::detail
