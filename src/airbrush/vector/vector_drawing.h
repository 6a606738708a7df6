// vector_drawing: the strokes of a view as a layered vector drawing, ready for SVG or PDF. One layer per
// stroke kind (per warm and cool style where a kind has both), in the order the renderer draws them, each
// named with its number first and the look's name for its style ("3 contour_cool"), so that pen-plotter tools
// take them as pens in order; optionally the shading underneath (the picture embedded, or flat regions and
// tone bands as paths) and the hidden parts in a dashed layer of their own.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "airbrush/core/enum_names.h"
#include "airbrush/image/image.h"
#include "airbrush/lines/stroke.h"
#include "airbrush/look/draw_style.h"

namespace airbrush {

/// How strokes become paths.
enum class VectorStrokes {
  /// Each stroke as filled outlines that keep its taper, its width along it, its soft profile (three nested
  /// outlines of rising opacity) and its warm-to-cool color (in steps): for illustrators.
  outline,
  /// Each stroke as a polyline with a stroke width, strokes that meet end to end merged, the order in each
  /// layer chosen to keep pen-up travel short: for pen plotters.
  centerline,
};
inline constexpr EnumNames<VectorStrokes, 2> kVectorStrokesNames{"stroke style", {"outline", "centerline"}};
/// "outline", "centerline"; parse throws Error naming `where` otherwise.
inline const char* vector_strokes_name(VectorStrokes s) {
  return kVectorStrokesNames.c_name(s);
}
inline VectorStrokes parse_vector_strokes(const std::string& name, const std::string& where) {
  return kVectorStrokesNames.parse(name, where);
}

/// How the shading goes under the strokes.
enum class VectorShading {
  embed,  ///< the rendered picture, as one embedded PNG
  none,   ///< nothing: the strokes alone
  fills,  ///< the figure split by its contours and parts into closed regions, each of its mean color
  tones,  ///< those regions split again into bands of their shading's tones, each of its own color
};
inline constexpr EnumNames<VectorShading, 4> kVectorShadingNames{"vector shading",
                                                                 {"embed", "none", "fills", "tones"}};
/// "embed", "none", "fills", "tones".
inline const char* vector_shading_name(VectorShading s) {
  return kVectorShadingNames.c_name(s);
}

/// One path: a filled outline, or a stroked polyline.
struct VectorPath {
  std::vector<glm::vec2> points;  ///< pixels, y down
  bool closed = false;            ///< outlines always are
  glm::vec3 color{0.0f};          ///< linear RGB
  float opacity = 1.0f;           ///< of the fill, or of the stroke
  float width = 0.0f;             ///< 0: filled; otherwise the stroke width in pixels
  /// A filled path of several closed rings (a region's holes, its separate pieces): where each ring after
  /// the first begins in `points`. The rings of a region turn so that the non-zero rule fills it.
  std::vector<std::uint32_t> ring_starts;
  /// A filled path also edged with a hairline (kRegionEdgeWidth) of its own color, which covers the seam
  /// that antialiasing leaves between two filled regions that meet exactly.
  bool edge = false;
};
inline constexpr float kRegionEdgeWidth = 0.5f;

struct VectorLayer {
  std::string label;  ///< "1 valley", "4 contour_warm", "6 hidden": its number first
  std::string name;   ///< "valley", "contour_warm", "hidden": for ids
  bool dashed = false;
  std::vector<VectorPath> paths;  ///< in drawing (and plotting) order
  /// The part of the figure it draws ("" for a figure of one part): a figure of several parts has one set
  /// of kind layers per part, one after another, which the SVG nests in a layer per part.
  std::string part;
  /// A blur (the standard deviation, pixels) over the layer as a whole, inside the figure: the tone
  /// bands' airbrush. 0: none.
  float soften = 0.0f;
  /// The outline the layer is clipped to (its rings as in VectorPath::ring_starts), if any: the fill
  /// regions' figure, so that their hairline edges do not spill out of it.
  std::optional<VectorPath> clip;
};

struct VectorDrawing {
  int width = 0, height = 0;     ///< pixels: the SVG's viewBox, the PDF's page in points
  std::optional<Image> shading;  ///< the picture under the lines (linear, straight alpha), if embedded
  /// The shading as filled paths (fills or tones), under the strokes, if asked for.
  std::optional<VectorLayer> regions;
  /// With regions: the picture's opaque background (linear RGB), a rectangle under everything, if it has one.
  std::optional<glm::vec3> background;
  std::vector<VectorLayer> layers;
};

struct VectorOptions {
  VectorShading shading = VectorShading::embed;
  int tone_levels = 8;         ///< tones: the tones in each region
  float soften_pixels = 0.0f;  ///< tones: the blur over the bands (VectorLayer::soften)
  VectorStrokes strokes = VectorStrokes::outline;
  bool hidden = false;        ///< add the hidden parts of strokes, dashed, in a last layer
  float merge_pixels = 1.5f;  ///< centerline: ends closer than this join into one path
};

/// What a front end (the CLI, a jobs line, Python) asks of a drawing, as given: "" or nullopt where a
/// value was not given.
struct VectorRequest {
  std::string shading, strokes;  ///< "embed", "none", "fills" or "tones[:N]"; "outline" or "centerline"
  bool hidden = false;
  std::optional<float> merge_pixels;   ///< 0 to 100, and only for centerlines (outlines are not merged)
  std::optional<float> soften_pixels;  ///< 0 to 20, and only for tones
};
/// The options for `request`, with the defaults (embed, 8 tones, outline, 1.5 px) where it gives none.
/// Throws Error::in_field naming the key (vector_shading, vector_strokes, vector_merge, vector_soften) of a
/// value that is not one of these or does not apply.
VectorOptions check_vector_request(const VectorRequest& request);

/// The drawing of `strokes` (one view's, in its pixels) as `draw` styles them, with `depth_reference` the
/// eye-space depth that width by depth is relative to (as the renderer's). Every kind it draws gets
/// its layer, empty or not, so that the frames of a turntable share their layers. Hidden strokes are only
/// used with options.hidden.
///
/// `picture`, if given, is the render the strokes go over (width x height): embedded underneath when
/// options.shading is embed (fills and tones are added by the caller, who has the part of each pixel), and
/// in any case what each path's opacity is matched against. The renderer blends lines in
/// linear light, SVG and PDF viewers in sRGB, where the same opacity looks heavier; each path's opacity is
/// chosen so that over the picture's color where it lies it gives the renderer's result.
VectorDrawing make_vector_drawing(const std::vector<Stroke>& strokes, const DrawStyle& draw,
                                  float depth_reference, int width, int height, const VectorOptions& options,
                                  const Image* picture = nullptr);

/// The same for a figure of several parts (`part_names`, one per part; a stroke's part indexes it), part p
/// drawn in styles[style_of_part[p]]: the kind layers of each part in turn, numbered on through the parts,
/// each layer marked with its part. One part is the drawing above.
VectorDrawing make_vector_drawing(const std::vector<Stroke>& strokes, const std::vector<DrawStyle>& styles,
                                  const std::vector<std::uint32_t>& style_of_part,
                                  const std::vector<std::string>& part_names, float depth_reference,
                                  int width, int height, const VectorOptions& options,
                                  const Image* picture = nullptr);

/// Pen travel over a drawing, layer by layer in path order, each layer from the origin (the pen's home),
/// as vpype's `stat` counts it: in all, and for each layer.
struct PenTravel {
  double pen_up_px = 0.0;    ///< moving between paths
  double pen_down_px = 0.0;  ///< along paths (a closed one back to its start)
  std::size_t paths = 0, points = 0;
  struct Layer {
    std::string label;  ///< the layer's label ("4 contour_warm")
    double pen_up_px = 0.0, pen_down_px = 0.0;
    std::size_t paths = 0, points = 0;
  };
  std::vector<Layer> layers;  ///< in drawing order, empty ones too
  /// The fill or tone regions' paths and points (VectorDrawing::regions), which no pen draws.
  std::size_t region_paths = 0, region_points = 0;
};
PenTravel pen_travel(const VectorDrawing& drawing);

}  // namespace airbrush
