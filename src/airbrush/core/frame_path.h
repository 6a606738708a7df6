// frame_path: how a sequence's frames are named beside the output they were asked for.
#pragma once

#include <string>

namespace airbrush {

/// The file of frame `i` of a sequence written to `out`: OUT_0007.png beside OUT.png (four digits at least).
std::string frame_path(const std::string& out, int i);

}  // namespace airbrush
