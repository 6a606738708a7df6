// The key light: the one light of a picture, as the direction towards it in eye space (x right, y up, +z
// towards the viewer; need not be unit). A look holds one; the map's shading and highlight, its rim, the
// strokes' warm/cool rule, the exporters and the studio's gizmo all follow it.
#pragma once

#include <glm/vec3.hpp>

namespace airbrush {

/// The default key light: upper left, in front.
inline constexpr glm::vec3 kDefaultKeyLight{-0.45f, 0.55f, 0.70f};

}  // namespace airbrush
