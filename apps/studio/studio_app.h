// StudioApp: the interactive studio: one window with Dear ImGui panels over the live portrait. It owns the
// pieces and runs the frame; each piece keeps its own state:
//   StudioWindow (window.h)         the window, its context and Dear ImGui
//   DocumentSession (document_session.h)  the document, undo, saved state, autosave, recent files, layout
//   Painting, MapPreview            the open painting and the map (the whole look's, the selected part's)
//   Viewport (viewport.h)           the mesh, the view, the portraits, picking
//   CaptureEditor, Dialogs, ScriptRunner, and the panels (panels.h), placed by ScreenLayout (layout.h)
//
// Every edit changes the document; at the end of each frame with no mouse button held, the document is
// committed to the undo history, so every edit can be undone whatever widget made it.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "capture_editor.h"
#include "dialogs.h"
#include "document.h"
#include "document_session.h"
#include "map_preview.h"
#include "painting.h"
#include "panels.h"
#include "recording.h"
#include "script.h"
#include "viewport.h"
#include "window.h"

namespace airbrush::studio {

struct StudioOptions {
  std::string mesh = "builtin:head";
  std::string look;
  std::string screenshot;  ///< render a few frames, save the window here, exit
  std::string script;      ///< run these actions, one a frame (script.h), then exit
  std::string recovery = default_recovery_path();
  int width = 1400, height = 900;
  /// `mesh`, loaded by check_inputs before any window opens (and used by StudioApp instead of loading it
  /// again).
  std::shared_ptr<const MeshData> preloaded;
};

/// Checks everything the command line names before a window is opened, as the CLI checks its inputs: the
/// look (and its capture) and the mesh load (the mesh is kept in options.preloaded), the script is readable,
/// the screenshot's folder exists. Throws Error naming the file.
void check_inputs(StudioOptions& options);

class StudioApp {
 public:
  /// Opens the window and what the options name (a bad mesh or look is an Error, as the CLI's are).
  explicit StudioApp(const StudioOptions& options);
  /// Runs until the window closes; returns the exit code.
  int run();

  // Actions, shared by the menus, drag-and-drop and scripts. Each reports bad input in the UI, never throws.
  void open_mesh(const std::string& path);
  void open_look(const std::string& path);
  void open_painting(const std::string& path);
  /// Opens a look, a painting or a mesh by what file_kind says the file is: the one rule for
  /// drag-and-drop and recent files.
  void open_any(const std::string& path);
  /// A file dropped at window point `at`: an image dropped on a part of the figure becomes that part's map
  /// (its lit sphere, the image source); anything else opens as open_any does.
  void open_dropped(const std::string& path, glm::vec2 at);
  void save_look_to(const std::string& path);
  /// Saves the map the Shading panel shows (the selected part's, or the look's).
  void save_map_to(const std::string& path);
  void export_render(const std::string& path, int width, int height);
  /// Records the view's turntable of `frames` frames at width x height to a video or numbered PNGs, on a
  /// thread of its own (the status bar shows its progress; one at a time).
  void record_turntable(const std::string& path, int frames, int width, int height);
  bool recording() const { return recording_ && !recording_->finished(); }
  /// Makes `doc` the document and brings what it names into the studio: its mesh loaded if it is another
  /// one, its painting if another. The one way a whole document arrives: open, undo, redo and recovery.
  void apply_document(const StudioDocument& doc);
  void undo();
  void redo();
  /// Adds a capture triangle with these corners on the painting, placed at a fresh spot on the disk.
  void add_region(const std::array<glm::vec2, 3>& source);
  /// A click at window point `at`: in the viewport, selects the part under it (none over the background).
  void click(glm::vec2 at);
  /// Selects the part named `name` ("": none, the whole look) for the Shading and Lines panels.
  void select_part(const std::string& name);
  /// Shows or hides the part named `name`, as its toggle in the Parts panel does.
  void show_part(const std::string& name, bool shown);
  /// Sets the look's value at JSON pointer `pointer` (a key of the look file: "/lines/ridge/width") to
  /// `value` in what the Shading and Lines panels edit: the selected part's rule, or the whole look. An
  /// unknown key or a bad value is an Error naming the pointer.
  void set_look_value(const std::string& pointer, const nlohmann::json& value);
  void save_screenshot(const std::string& path);

  StudioDocument& document() { return session_.doc(); }
  const std::string& error() const { return dialogs_.error(); }
  void show_error(const std::string& message) { dialogs_.show_error(message); }
  /// Runs `action`, showing an Error it throws in the UI (and on stderr) instead.
  void reporting_errors(const std::function<void()>& action);
  void request_quit() { quit_requested_ = true; }
  void set_exit_code(int code) { exit_code_ = code; }

 private:
  /// open_mesh and open_look less the reporting: they throw Error.
  void load_mesh_file(const std::string& path);
  void load_look_file(const std::string& path);
  void frame();
  void draw_viewport(const ScreenLayout& layout);
  void draw_panels(const ScreenLayout& layout);
  void draw_menu();
  void draw_status_bar(const ScreenLayout& layout);
  void handle_shortcuts();
  DialogActions dialog_actions();
  /// The selected part, or null (the whole look).
  const MeshPart* selected_part() const;
  /// The part of the figure named `name`; Error where there is none.
  const MeshPart& part_named(const std::string& name) const;
  /// A mouse button is held or a capture corner dragged: edits are still under way.
  bool busy() const;

  StudioOptions options_;
  StudioWindow window_;  ///< first: its context outlives everything drawn in it
  DocumentSession session_;
  Painting painting_;
  MapPreview map_;                                 ///< the look's map, which the viewport draws with
  MapPreview part_map_;                            ///< the selected part's, for the Shading panel's preview
  std::unique_ptr<TurntableRecording> recording_;  ///< the last turntable recorded (or being recorded)
  bool recording_reported_ = true;                 ///< its end told in the status bar or as an error
  Viewport viewport_;
  CaptureEditor capture_;
  Dialogs dialogs_;
  ScriptRunner script_;
  ShadingPanelState shading_panel_;
  PartsPanelState parts_panel_;
  std::string viewport_error_;  ///< why the viewport could not be drawn last frame
  bool quit_requested_ = false;
  int frames_ = 0;
  double last_frame_ms_ = 0.0;
  int exit_code_ = 0;
};

}  // namespace airbrush::studio
