// ScriptRunner: scripted sessions (--script FILE), for tests and demos: one action a frame, through the same
// actions the menus, the panels and the capture editor use. Lines (# starts a comment):
//   open_mesh PATH | open_painting PATH | open_look PATH | source palette|image|regions
//   add_triangle X,Y X,Y X,Y          a capture triangle with these corners on the painting (pixels)
//   move_target T K NX,NY             drag corner K of triangle T on the disk to the disk point (NX, NY)
//   move_source T K X,Y               drag corner K of triangle T on the painting
//   click X,Y                         a click at this window point (in the viewport: selects the part there)
//   select_part NAME | select_part -  select a part by name, or none (the whole look)
//   show_part NAME on|off             the Parts panel's visibility toggle
//   drop PATH X,Y                     a file dropped at this window point (on a part: an image is its map)
//   set POINTER JSON                  a look key ("/lines/ridge/width 5") in what the panels edit: the
//                                     selected part's own rule, or the whole look
//   undo | redo | save_look PATH | save_map PATH | export PATH WxH | screenshot PATH | quit
//   record PATH FRAMES WxH            File > Record turntable (the next action waits for it to end)
#pragma once

#include <string>
#include <vector>

namespace airbrush::studio {

class StudioApp;

class ScriptRunner {
 public:
  /// The script at `path` (empty: no script). Throws Error when it cannot be read.
  explicit ScriptRunner(const std::string& path);
  bool active() const { return !path_.empty(); }
  /// Runs the next action on `app`. False when the script is over: its end, `quit`, or an action that
  /// failed (the error shown, the exit code 2).
  bool step(StudioApp& app);

 private:
  void run(StudioApp& app, const std::string& line);

  std::string path_;
  std::vector<std::string> lines_;
  std::size_t next_ = 0;
};

}  // namespace airbrush::studio
