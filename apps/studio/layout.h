// The studio's screen layout, in one place: every panel's rectangle and the viewport's, from the window's
// size and the docked capture editor's height. Panels left and right, the menu bar above, the status bar
// below and the capture editor docked under the viewport, which fills what they leave, so the model always
// stays in view.
#pragma once

#include <algorithm>

namespace airbrush::studio {

/// A rectangle of the window, in pixels from its top left (as Dear ImGui places windows).
struct ScreenRect {
  float x = 0, y = 0, width = 0, height = 0;
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

struct ScreenLayout {
  static constexpr float kLeftColumn = 346, kRightColumn = 246, kMenuBar = 20, kStatusBar = 26, kGap = 8;
  static constexpr float kShadingHeight = 520, kViewHeight = 300;

  float window_width = 0, window_height = 0;
  ScreenRect shading, lines;  ///< the left column
  ScreenRect view, parts;     ///< the right column
  ScreenRect capture;         ///< docked under the viewport: its bottom on the status bar
  float capture_tallest = 0;  ///< the capture editor's largest height
  ScreenRect viewport, status;

  /// The layout of a `width` x `height` window whose capture editor is `capture_height` tall (its title
  /// bar when folded).
  static ScreenLayout of(float width, float height, float capture_height) {
    ScreenLayout l;
    l.window_width = width, l.window_height = height;
    const float top = kMenuBar + kGap, bottom = height - kStatusBar - 4;
    const float left_width = kLeftColumn - 2 * kGap, right_width = kRightColumn - 2 * kGap;
    l.shading = {kGap, top, left_width, kShadingHeight};
    const float lines_top = top + kShadingHeight + kGap;
    l.lines = {kGap, lines_top, left_width, std::clamp(bottom - lines_top, 120.0f, 440.0f)};
    l.view = {width - kRightColumn + kGap, top, right_width, kViewHeight};
    const float parts_top = top + kViewHeight + kGap;
    l.parts = {l.view.x, parts_top, right_width, std::max(bottom - parts_top, 120.0f)};
    const float middle = std::max(width - kLeftColumn - kRightColumn, 16.0f);
    l.capture_tallest = std::max(140.0f, 0.75f * (height - kMenuBar - kStatusBar));
    l.capture = {kLeftColumn, height - kStatusBar - capture_height, middle, capture_height};
    l.viewport = {kLeftColumn, kMenuBar, middle,
                  std::max(height - kMenuBar - kStatusBar - capture_height, 16.0f)};
    l.status = {0, height - kStatusBar, width, kStatusBar};
    return l;
  }
};

}  // namespace airbrush::studio
