// Dialogs: the studio's modal windows, one at a time: an error, the offer to restore a crashed session, the
// unsaved-changes prompt on quitting, and the file dialog (a path to type or pick from its folder's
// listing). Each is asked for with a call and drawn by draw(), which hands the user's answer to the
// actions it is given.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "document.h"

namespace airbrush::studio {

/// What the dialogs' buttons do.
struct DialogActions {
  std::function<void(const StudioDocument&)> restore;  ///< "Restore" the crashed session's document
  std::function<void()> save_and_quit, quit, cancel_quit;
};

class Dialogs {
 public:
  /// Shows `message` (and writes it to stderr); error() keeps the last one.
  void show_error(const std::string& message);
  const std::string& error() const { return error_; }
  /// Asks for a path, starting at `start` (empty: the working folder), and calls `action` with it on OK.
  void ask_path(const std::string& title, const std::string& start,
                std::function<void(const std::string&)> action);
  void offer_recovery(StudioDocument recovered) { recovered_ = std::move(recovered), open_recovery_ = true; }
  /// Asks whether to save the unsaved changes before quitting (until an answer).
  void confirm_quit() { confirming_quit_ = true; }
  bool confirming_quit() const { return confirming_quit_; }

  /// Draws the open dialog, if any; a button's answer goes to `actions`.
  void draw(const DialogActions& actions);

  int export_size[2] = {1600, 2000};  ///< the size File > Export render asks for
  int turntable_frames = 72;          ///< the frames File > Record turntable records

 private:
  void draw_quit_prompt(const DialogActions& actions);
  void draw_file_dialog();

  std::string error_;
  bool open_error_ = false, open_recovery_ = false, confirming_quit_ = false;
  std::optional<StudioDocument> recovered_;
  std::string path_title_, path_;
  std::function<void(const std::string&)> path_action_;
};

}  // namespace airbrush::studio
