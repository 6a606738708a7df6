// StudioDocument: everything the user edits in the studio, as one plain value the undo history can copy.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "airbrush/look/look.h"
#include "airbrush/shading/regions.h"

namespace airbrush::studio {

struct StudioDocument {
  std::string mesh = "builtin:head";
  Look look = default_look();
  /// The capture: the painting and its triangles (used when look.source is regions).
  std::string art_path;
  std::vector<Region> regions;

  /// Field by field, so that an edit to a field the JSON forgot still counts as a change.
  bool operator==(const StudioDocument&) const = default;
  /// The whole document as JSON (the recovery file's format) and back; from_json throws Error naming `where`.
  nlohmann::json to_json() const;
  static StudioDocument from_json(const nlohmann::json& j, const std::string& where);
};

/// Undo and redo over document snapshots. commit() records the current state when it differs from the
/// last one recorded, so every edit, however it was made, can be undone.
class UndoHistory {
 public:
  explicit UndoHistory(StudioDocument initial) : states_{std::move(initial)} {}
  /// Records `doc` as a new state if it differs from the current one; drops any redo states. True if
  /// recorded.
  bool commit(const StudioDocument& doc);
  bool can_undo() const { return index_ > 0; }
  bool can_redo() const { return index_ + 1 < states_.size(); }
  const StudioDocument& undo();
  const StudioDocument& redo();
  const StudioDocument& current() const { return states_[index_]; }
  /// Forgets the history and starts from `doc` (after opening a file).
  void reset(StudioDocument doc);

 private:
  std::vector<StudioDocument> states_;
  std::size_t index_ = 0;
  static constexpr std::size_t kLimit = 200;
};

/// Saves the look (and, for a regions look, the capture as `<look>.regions.json` beside it), atomically.
void save_document_look(const StudioDocument& doc, const std::string& look_path);

/// Writes the recovery file atomically; reads it back (nullopt when absent or unreadable).
void write_recovery(const StudioDocument& doc, const std::string& path);
std::optional<StudioDocument> read_recovery(const std::string& path);
/// The recovery file's path: $XDG_CACHE_HOME/airbrush/recovery.json or ~/.cache/airbrush/recovery.json.
std::string default_recovery_path();

/// The studio's layout as it is remembered between sessions (studio_layout.json in the config folder).
struct StudioLayout {
  static constexpr float kMinCaptureHeight = 120.0f, kMaxCaptureHeight = 2000.0f;
  float capture_height = 380.0f;  ///< the docked capture editor's height when open, pixels
  bool operator==(const StudioLayout&) const = default;
};
/// The layout in `path`: the default where the file is absent, damaged or holds a value of the wrong type,
/// and a height out of range brought to the nearest allowed one. Never throws.
StudioLayout read_layout(const std::string& path);
/// Writes the layout atomically, creating the folder. Throws Error.
void write_layout(const StudioLayout& layout, const std::string& path);

}  // namespace airbrush::studio
