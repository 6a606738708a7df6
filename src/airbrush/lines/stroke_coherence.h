// stroke_coherence: how steady a sequence's strokes are, by two measures. Pop: the share of the visible
// stroke length of frame t that, moved into frame t+1 with the mesh's exact motion, finds no visible stroke
// of frame t+1 within 1.5 pixels (strokes that vanish or jump). Drift: the median change of the brush
// parameter u at those matched points (a texture sliding along its stroke). `airbrush lines --strokes
// --coherence` reports both over a sequence.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "airbrush/lines/camera.h"
#include "airbrush/lines/stroke.h"

namespace airbrush {

/// Pop and drift from one frame to the next.
struct CoherenceStep {
  double visible_length = 0.0;   ///< the first frame's visible strokes, pixels
  double popped_length = 0.0;    ///< of it, what finds no visible stroke of the next frame within the radius
  std::vector<float> u_changes;  ///< |change of u| at the matched points where both frames' strokes have u
};

/// The step from `a` (seen through `camera_a`) to `b` (through `camera_b`): a's visible strokes sampled
/// every pixel or less, moved into b's view (by `positions_b`, the mesh's vertices in b's frame, where the
/// mesh deforms and a's strokes have surface points; else unprojected and reprojected), each sample matched
/// to b's nearest visible stroke within `radius` pixels.
CoherenceStep coherence_step(const std::vector<Stroke>& a, const Camera& camera_a,
                             const std::vector<Stroke>& b, const Camera& camera_b,
                             const std::vector<glm::vec3>* positions_b = nullptr, float radius = 1.5f);

/// Pop and drift over a sequence, fed frame by frame.
class CoherenceMeter {
 public:
  /// Adds the next frame: its strokes (with u to measure drift) and its camera.
  void add(const std::vector<Stroke>& strokes, const Camera& camera,
           const std::vector<glm::vec3>* positions = nullptr);
  /// The mean over the steps so far of each step's popped share of its visible length (0 .. 1).
  double pop() const { return steps_ ? pop_sum_ / double(steps_) : 0.0; }
  /// The median |change of u| over every matched point of every step, pixels.
  double drift() const;
  std::size_t steps() const { return steps_; }

 private:
  std::vector<Stroke> previous_;
  Camera previous_camera_;
  bool has_previous_ = false;
  std::size_t steps_ = 0;
  double pop_sum_ = 0.0;
  std::vector<float> u_changes_;
};

}  // namespace airbrush
