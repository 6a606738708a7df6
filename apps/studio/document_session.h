// DocumentSession: the document being edited and everything kept about it between edits: the undo history,
// what was last saved (for the unsaved-changes prompt), the look's file, the autosave to the recovery file,
// the recent files and the remembered layout. No window or GL: the tests drive it directly.
#pragma once

#include <chrono>
#include <deque>
#include <optional>
#include <string>

#include "document.h"

namespace airbrush::studio {

class DocumentSession {
 public:
  /// `recovery`: the autosave file. With `remember` (an interactive session, not a scripted one), the
  /// layout is read from and stored to the config folder and a recovery file left by a crash is offered.
  DocumentSession(std::string recovery, bool remember);

  StudioDocument& doc() { return doc_; }
  const StudioDocument& doc() const { return doc_; }

  /// Records the document in the undo history if it changed (call when no edit is under way).
  void commit() { history_.commit(doc_); }
  bool can_undo() const { return history_.can_undo(); }
  bool can_redo() const { return history_.can_redo(); }
  /// The state before (after) the current one; the caller applies it (it may name another mesh).
  const StudioDocument& undo() { return history_.undo(); }
  const StudioDocument& redo() { return history_.redo(); }

  /// The document as it is now was opened or saved (to `look_path`, if given): the history starts here
  /// after an open, and there are no unsaved changes.
  void opened(const std::string& look_path);
  void saved(const std::string& look_path);
  bool unsaved() const { return !(doc_ == saved_); }
  const std::string& look_path() const { return look_path_; }

  /// Writes the recovery file if the document changed and the last autosave is `every` ago or more.
  /// Failures are silent: the next one tries again.
  void autosave_if_due(std::chrono::seconds every = std::chrono::seconds(5));
  /// What a crashed session left, if it differs from the document now (read once, at the first call).
  std::optional<StudioDocument> take_recovered();
  /// A clean exit: the recovery file is removed.
  void end_cleanly();

  /// The files opened lately, newest first (at most 10), stored in the config folder.
  const std::deque<std::string>& recent() const { return recent_; }
  void remember_recent(const std::string& path);

  /// The capture editor's height and so on, as the user left them.
  StudioLayout layout;
  /// Stores `layout` if it changed since it was last stored (not while `busy`: mid-drag).
  void store_layout_if_changed(bool busy);

 private:
  StudioDocument doc_;
  UndoHistory history_{StudioDocument{}};
  StudioDocument saved_, autosaved_;
  std::string look_path_, recovery_;
  bool remember_;
  bool recovery_read_ = false;
  std::chrono::steady_clock::time_point last_autosave_ = std::chrono::steady_clock::now();
  std::deque<std::string> recent_;
  StudioLayout stored_layout_;
};

}  // namespace airbrush::studio
