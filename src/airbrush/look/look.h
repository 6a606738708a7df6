// Look: everything about a picture except the mesh and the camera: the shading source and its
// post-processing, the line styles, the image blur and the background. Stored as versioned JSON.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/core/enum_names.h"
#include "airbrush/look/draw_style.h"
#include "airbrush/shading/key_light.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/map_color.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/post.h"

namespace airbrush {

enum class ShadingSource { palette, image, regions };
inline constexpr EnumNames<ShadingSource, 3> kShadingSourceNames{"shading source",
                                                                 {"palette", "image", "regions"}};

/// A part rule (look version 3): the parts whose name or material `match` matches (a shell glob; the first
/// rule that matches a part decides for it) are drawn or not, and with the look's shading and lines
/// overridden by this rule's: objects with the same keys as the look's own "shading" and "lines", naming only
/// what changes. Kept as written (with relative file paths resolved), so they apply over whatever the look
/// is when drawn.
struct PartRule {
  std::string match;
  bool visible = true;
  nlohmann::json shading, lines;  ///< null where the rule changes none of it

  bool operator==(const PartRule&) const = default;
};

/// Where a look named a file ("look.json: parts[1].shading.image.path"), so that an error reading the file
/// can say which look and key named it. Not part of the look's value: any two compare equal.
struct NamedIn {
  std::string where;
  bool operator==(const NamedIn&) const { return true; }
};

/// The name a look's errors start with: the file it was read from, or "look".
struct Look;
const std::string& look_name(const Look& look);

/// A look is what it draws with (DrawStyle: the line and stroke styles, the blur and the background) and
/// how its lit-sphere map is made (the rest).
struct Look : DrawStyle {
  static constexpr int kVersion = 3;

  ShadingSource source = ShadingSource::palette;
  /// The key light: the direction towards it in eye space. The one light of a look: the palette's shading
  /// and highlight, the rim's warm side, the warm/cool rule of the lines and the studio's gizmo all follow
  /// it.
  glm::vec3 light = kDefaultKeyLight;
  PaletteParams palette;               ///< source palette
  std::string image_path;              ///< source image: a painted lit sphere or matcap
  std::optional<Circle> image_circle;  ///< its disk; found automatically when absent
  /// Its specular layer: a second painting of the same sphere (same disk), making the map two-layer.
  std::string image_specular_path;
  bool image_rgbk = false;    ///< image_path names one of Polyscope's four RGBK images (map_file.h)
  std::string regions_path;   ///< source regions: a spec file (see regions.h)
  NamedIn map_file_named_in;  ///< where image_path or regions_path was read from, if from a file
  NamedIn read_from;          ///< the file (or "look") the look was parsed from, for its errors
  int map_size = 512;
  Parameterization parameterization = Parameterization::orthographic;
  PostParams post;
  /// The surface's color (shading "color"): none, a color or gradient applied to the map, or the mesh's
  /// own vertex colors or base color texture, applied per pixel (map_color.h).
  SurfaceColor color;
  /// How parts differ from the look (version 3); none: every part is drawn with the look itself.
  std::vector<PartRule> parts;

  bool operator==(const Look&) const = default;
};

/// `look` with `rule`'s overrides read over it (and no part rules of its own). Throws Error naming `where`
/// (the look's file) and the rule's path for a bad key or value.
Look apply_rule(const Look& look, const PartRule& rule, const std::string& where = "look",
                const std::string& path = "parts[0]");

/// The default look: a warm air-brushed skin palette with a soft warm/cool rim, and soft warm/cool lines.
Look default_look();

/// Parses a look; `where` names the file and `base_dir` resolves relative paths. Validation is strict: an
/// unknown key, a wrong type or a bad value is an Error naming the JSON path. Absent keys keep the defaults.
Look parse_look(const nlohmann::json& json, const std::string& where, const std::string& base_dir);
/// Reads a look file.
Look load_look(const std::string& path);
/// The look as JSON (every key written, floats as float_as_written gives them), which parse_look reads
/// back to the same look.
nlohmann::json to_json(const Look& look);
/// The look as a file holds it: to_json's value, indented, with keys in reading order (version, light,
/// shading, lines; a style's fields as the docs list them). load_look reads it back to an equal look.
std::string look_text(const Look& look);
/// Writes the look atomically.
void save_look(const Look& look, const std::string& path);

}  // namespace airbrush
