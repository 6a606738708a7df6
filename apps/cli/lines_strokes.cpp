#include "lines_strokes.h"

#include <sstream>

namespace airbrush::cli {

std::vector<Stroke> find_strokes(const MeshData& mesh, const Camera& cam, const glm::vec3& light_eye,
                                 const std::vector<StrokeSettings>& settings,
                                 const std::vector<std::uint32_t>& settings_of_part, SearchMethod method,
                                 StrokeStats& stats, ViewStrokeScratch* scratch) {
  std::vector<Stroke> strokes;
  find_figure_strokes(mesh, cam, light_eye, settings, settings_of_part, nullptr, method, strokes, &stats,
                      scratch);
  return strokes;
}

nlohmann::json strokes_json(const MeshData& mesh, const Camera& cam, const std::vector<Stroke>& strokes,
                            const StrokeStats& stats) {
  nlohmann::json j;
  j["width"] = cam.width;
  j["height"] = cam.height;
  j["projection"] = cam.orthographic ? "orthographic" : "perspective";
  nlohmann::json list = nlohmann::json::array();
  std::size_t under_6px = 0;
  for (const Stroke& s : strokes) {
    nlohmann::json points = nlohmann::json::array();
    const bool tracked = s.id != 0 && s.u.size() == s.points.size();
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      const glm::vec4& p = s.points[i];
      points.push_back(tracked ? nlohmann::json{p.x, p.y, p.z, p.w, s.u[i]}
                               : nlohmann::json{p.x, p.y, p.z, p.w});
    }
    nlohmann::json js = {{"kind", stroke_kind_name(s.kind)},
                         {"part", mesh.topology().parts[s.part].name},
                         {"closed", s.closed},
                         {"points", std::move(points)}};
    if (tracked) js["id"] = s.id;
    if (!s.visible) js["visible"] = false;
    if (!s.fade.empty()) js["fade"] = s.fade;
    list.push_back(std::move(js));
    if (s.visible && s.screen_length() < 6.0f) ++under_6px;
  }
  j["strokes"] = std::move(list);
  nlohmann::json counts, chains;
  for (std::size_t k = 0; k < kStrokeKindCount; ++k) {
    const std::string name(stroke_kind_name(static_cast<StrokeKind>(k)));
    counts[name] = stats.strokes[k];
    chains[name] = stats.chains[k];
  }
  j["stroke_counts"] = std::move(counts);
  j["chain_counts"] = std::move(chains);
  j["strokes_dropped_short"] = stats.dropped_short;
  j["strokes_under_6px"] = under_6px;
  j["depth_raster_ms"] = stats.depth_raster_ms;
  j["strokes_ms"] = stats.strokes_ms;
  j["triangles"] = mesh.topology().face_count();
  j["edges"] = mesh.topology().edge_count();
  return j;
}

std::string strokes_summary(const nlohmann::json& j) {
  std::ostringstream out;
  out << "  strokes (" << j["width"].get<int>() << "x" << j["height"].get<int>() << ", "
      << j["projection"].get<std::string>() << "): " << j["strokes"].size() << "\n";
  for (const auto& [kind, n] : j["stroke_counts"].items())
    if (n.get<std::size_t>() > 0) out << "    " << kind << ": " << n.get<std::size_t>() << "\n";
  out << "    dropped as shorter than the minimum: " << j["strokes_dropped_short"].get<std::size_t>() << "\n";
  return out.str();
}

}  // namespace airbrush::cli
