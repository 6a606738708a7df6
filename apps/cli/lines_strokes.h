// `airbrush lines --strokes`: the visible strokes of one view as screen-space polylines, found by the
// pipeline the renderer draws them with (find_view_strokes), visibility against the mesh's CPU depth.
#pragma once

#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/figure_strokes.h"
#include "airbrush/lines/mesh_data.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush::cli {

/// The strokes of the view `cam` of `mesh` under the key light `light_eye` (eye space), each part as
/// settings[settings_of_part[p]] asks (find_figure_strokes), visible against the mesh's CPU depth.
std::vector<Stroke> find_strokes(const MeshData& mesh, const Camera& cam, const glm::vec3& light_eye,
                                 const std::vector<StrokeSettings>& settings,
                                 const std::vector<std::uint32_t>& settings_of_part, SearchMethod method,
                                 StrokeStats& stats, ViewStrokeScratch* scratch = nullptr);

/// `strokes` of the view `cam` of `mesh` as JSON: width, height, projection, strokes [{kind, part, closed,
/// points [[x, y, depth, warm], ...]}] (tracked strokes: an "id" each and u a fifth value per point),
/// counts from `stats`, triangles and edges.
nlohmann::json strokes_json(const MeshData& mesh, const Camera& cam, const std::vector<Stroke>& strokes,
                            const StrokeStats& stats);

/// A short summary of strokes_json's result, for people.
std::string strokes_summary(const nlohmann::json& strokes);

}  // namespace airbrush::cli
