// Look: everything about a picture except the mesh and the camera: the shading source and its
// post-processing, the line styles, the image blur and the background. Stored as versioned JSON.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/core/enum_names.h"
#include "airbrush/lines/feature_lines.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/palette.h"
#include "airbrush/shading/post.h"

namespace airbrush {

enum class ShadingSource { palette, image, regions };
inline constexpr EnumNames<ShadingSource, 3> kShadingSourceNames{"shading source",
                                                                 {"palette", "image", "regions"}};

struct LineStyle {
  bool enabled = true;
  glm::vec3 color{0.1f};  ///< linear RGB
  float width = 2.0f;     ///< pixels
  float opacity = 0.8f;   ///< 0..1 at the centre of the line
  float softness = 0.6f;  ///< 0: a hard edge (antialiased) .. 1: fades from the centre out

  bool operator==(const LineStyle&) const = default;
};

/// How lines become strokes (look version 2; a version 1 look reads as polygonal silhouettes, no hysteresis,
/// no taper and no minimum length, as it drew before strokes).
struct StrokeLook {
  /// Contours as the smooth zero set of the interpolated normals (drawn with the silhouette styles), or as
  /// the polygonal silhouette edges.
  bool smooth_contours = true;
  /// Creases go on along edges of at least this angle once an edge reached crease_degrees (<= it).
  float crease_low_degrees = 35.0f;
  float min_length_pixels = 4.0f;   ///< visible strokes shorter than this are not drawn
  float taper_pixels = 10.0f;       ///< width and opacity ramp up over this length from each open end
  float warm_blend = 0.15f;         ///< warm to cool over dot(normal, light) in [-warm_blend, warm_blend]
  float width_by_depth = 0.0f;      ///< 0..2: strokes nearer than the mesh's centre wider (see StrokeStyle)
  float width_by_curvature = 0.0f;  ///< 0..4: strokes thinner where they turn tightly (see StrokeStyle)
  /// Contour strokes darkest on the contour and fading into the surface (the paper's Fig. 1b), rather than
  /// centred on it.
  bool one_sided_contours = false;
  /// Suggestive contours (warm to cool like contours) and curvature ridges and valleys, with their
  /// thresholds (see StrokeSettings); off in version 1 looks.
  LineStyle suggestive{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  LineStyle curvature_ridge{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  LineStyle curvature_valley{false, glm::vec3(0.1f), 2.0f, 0.5f, 0.8f};
  float suggestive_threshold = 20.0f;
  /// Hidden parts of strokes drawn at this fraction of their opacity (0: not drawn, the default).
  float hidden_opacity = 0.0f;
  /// Hidden parts dashed with this period in pixels (0: solid, faint).
  float hidden_dash_pixels = 0.0f;
  float curvature_threshold = 12.0f;
  float curvature_low_threshold = 8.0f;

  bool operator==(const StrokeLook&) const = default;
};

struct Look {
  static constexpr int kVersion = 2;

  ShadingSource source = ShadingSource::palette;
  /// The key light: the direction towards it in eye space. The one light of a look: the palette's shading
  /// and highlight, the rim's warm side, the warm/cool rule of the lines and the studio's gizmo all follow
  /// it.
  glm::vec3 light{-0.45f, 0.55f, 0.70f};
  PaletteParams palette;               ///< source palette (its own `light` is set from `light` when used)
  std::string image_path;              ///< source image: a painted lit sphere or matcap
  std::optional<Circle> image_circle;  ///< its disk; found automatically when absent
  std::string regions_path;            ///< source regions: a spec file (see regions.h)
  int map_size = 512;
  Parameterization parameterization = Parameterization::orthographic;
  PostParams post;

  float crease_degrees = 50.0f;
  std::array<LineStyle, kLineKindCount> lines;  ///< indexed by LineKind
  StrokeLook strokes;
  float blur_pixels = 0.7f;             ///< image-space Gaussian blur of the render
  std::optional<glm::vec3> background;  ///< linear RGB; nullopt for transparent

  LineStyle& line(LineKind k) { return lines[static_cast<std::size_t>(k)]; }
  const LineStyle& line(LineKind k) const { return lines[static_cast<std::size_t>(k)]; }

  bool operator==(const Look&) const = default;
};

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
