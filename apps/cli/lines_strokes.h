// `airbrush lines --strokes`: the visible strokes of one view as screen-space polylines, framed as `render`
// frames its images.
#pragma once

#include <optional>
#include <string>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "airbrush/geometry/topology.h"
#include "airbrush/lines/camera.h"
#include "airbrush/lines/view_strokes.h"

namespace airbrush {
class LineHierarchy;
}

namespace airbrush::cli {

/// What `lines --strokes` was asked for.
struct StrokeRequest {
  CameraParams camera;
  int width = 1024, height = 1280;
  std::optional<glm::vec3> light;  ///< mesh coordinates; default: the default look's key light
  StrokeSettings settings;
};

/// The strokes of the request's view of `topology`: visibility against a CPU depth raster of the mesh.
/// JSON: width, height, projection, strokes [{kind, closed, points [[x, y, depth, warm], ...]}] and counts.
nlohmann::json strokes_json(const MeshTopology& topology, const StrokeRequest& request,
                            const LineHierarchy* hierarchy);

/// A short summary of strokes_json's result, for people.
std::string strokes_summary(const nlohmann::json& strokes);

}  // namespace airbrush::cli
