// stroke_tracking: strokes that keep their identity and their brush parameter from frame to frame of a
// sequence. Each frame's strokes are found afresh; the tracker then moves the previous frame's strokes into
// the new view with the mesh's exact motion (their points unprojected and reprojected where the mesh is
// rigid and the camera moves, their surface points on the new vertices where the mesh deforms) and lets
// every point of a new stroke vote for the previous stroke nearest it on screen, as Kalnins et al. 2003
// ("Coherent stylized silhouettes") do. A new stroke takes the identity of the previous stroke with most of
// its votes (a previous stroke goes to one new stroke only, the one it has most votes from: where a stroke
// splits the larger piece keeps it), and its parameter u from that parent: u = offset + arc length, the
// offset the weighted median of the votes', so u stays in pixels along the stroke and slides with it. A new
// stroke that runs against its parent is reversed, so u grows along the points of every stroke; a loop is
// turned to start where u wraps.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/depth_raster.h"
#include "airbrush/lines/stroke.h"

namespace airbrush {

struct TrackingSettings {
  /// A new stroke's point votes for the previous stroke nearest it within this many pixels on screen.
  float match_pixels = 3.0f;
  /// Hysteresis over time: a visible stroke that finds no successor is kept this many frames more, moved
  /// with the figure and fading out (its fade times 1 - k / (persist_frames + 1) in the k-th), where it
  /// stays visible; if it comes back meanwhile, the stroke found takes it over, identity and all. 0: off.
  int persist_frames = 0;
  /// A persisting stroke's point is visible unless the depth there lies in front of it by more than this
  /// fraction of the framed radius (StrokeSettings::depth_tolerance).
  float depth_tolerance = 0.015f;
};

/// What the last call to StrokeTracker::track did.
struct TrackingStats {
  std::size_t strokes = 0;    ///< strokes of the frame
  std::size_t kept = 0;       ///< of them, with a previous stroke's identity
  std::size_t inherited = 0;  ///< with a new identity but their parameter from a previous stroke (a split)
  std::size_t fresh = 0;      ///< new, with u from 0
  std::size_t persisted = 0;  ///< the previous frame's strokes kept on without a successor (persist_frames)
};

/// Carries stroke identities and parameters through a sequence, frame by frame.
class StrokeTracker {
 public:
  explicit StrokeTracker(TrackingSettings settings = {}) : settings_(settings) {}

  /// Gives this frame's `strokes` (seen through `camera`) their `id` and `u` from the previous frame's, and
  /// remembers them for the next. `positions`: this frame's mesh vertices, for a mesh that deforms (the
  /// strokes then need StrokeSettings::surface_points, and the same topology frame to frame); null where
  /// the mesh stays put and only the camera moves. The first frame's strokes get new ids and u from 0.
  /// With persist_frames, the strokes kept on are appended to `strokes`, visible against `depth` (this
  /// frame's; null: not tested).
  void track(std::vector<Stroke>& strokes, const Camera& camera,
             const std::vector<glm::vec3>* positions = nullptr, const DepthRaster* depth = nullptr);

  /// The settings from the next frame on.
  void set_settings(const TrackingSettings& settings) { settings_ = settings; }
  const TrackingSettings& settings() const { return settings_; }

  /// Forgets the previous frame: the next frame starts afresh.
  void reset() { previous_.reset(), ages_.clear(); }

  const TrackingStats& stats() const { return stats_; }

 private:
  struct Frame {
    std::vector<Stroke> strokes;
    Camera camera;
  };
  /// Appends the previous frame's visible strokes that found no successor (not `taken`) and have persisted
  /// fewer than persist_frames, moved into this frame and faded.
  void persist(const std::vector<Stroke>& previous, const std::vector<bool>& taken, const Camera& camera,
               const std::vector<glm::vec3>* positions, const DepthRaster* depth,
               std::vector<Stroke>& strokes);

  TrackingSettings settings_;
  std::optional<Frame> previous_;
  std::vector<std::pair<std::uint32_t, int>> ages_;  ///< frames each persisting stroke (by id) has gone on
  std::uint32_t next_id_ = 1;
  TrackingStats stats_;
};

/// Gives every stroke a new id from `next_id` on and u its arc length from its first point: the parameter
/// without tracking.
void number_strokes(std::vector<Stroke>& strokes, std::uint32_t& next_id);

}  // namespace airbrush
