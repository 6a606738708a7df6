// StudioApp: the interactive studio. One window (GLFW), Dear ImGui panels over the live portrait.
//
// Every edit changes `doc_`; at the end of each frame with no mouse button held, the document is committed to
// the undo history, so every edit can be undone whatever widget made it. The map is rebuilt whenever the
// shading part of the document changes.
#pragma once

#include <epoxy/gl.h>

#include <array>
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "airbrush/image/image.h"
#include "airbrush/render/portrait.h"
#include "airbrush/shading/lit_sphere.h"
#include "airbrush/shading/region_placement.h"
#include "airbrush/shading/regions_builder.h"
#include "document.h"
#include "panels.h"

struct GLFWwindow;

namespace airbrush::studio {

struct StudioOptions {
  std::string mesh = "builtin:head";
  std::string look;
  std::string screenshot;  ///< render a few frames, save the window here, exit
  std::string script;      ///< run these actions, one a frame (see script.cpp), then exit
  std::string recovery = default_recovery_path();
  int width = 1400, height = 900;
};

class StudioApp {
 public:
  explicit StudioApp(const StudioOptions& options);
  ~StudioApp();
  /// Runs until the window closes; returns the exit code.
  int run();

  // Actions, shared by the menus, drag-and-drop and scripts. Each reports bad input in the UI, never throws.
  void open_mesh(const std::string& path);
  void open_look(const std::string& path);
  void open_painting(const std::string& path);
  /// Opens a look, a painting or a mesh by what file_kind says the file is: the one rule for drag-and-drop
  /// and recent files.
  void open_any(const std::string& path);
  void save_look_to(const std::string& path);
  void save_map_to(const std::string& path);
  void export_render(const std::string& path, int width, int height);
  /// Makes `doc` the document and brings what it names into the studio: its mesh loaded if it is another
  /// one, its painting if another. The one way a whole document arrives: open, undo, redo and recovery.
  void apply_document(const StudioDocument& doc);
  void undo();
  void redo();
  /// Adds a capture triangle with these corners on the painting, placed at a fresh spot on the disk.
  void add_region(const std::array<glm::vec2, 3>& source);
  StudioDocument& document() { return doc_; }
  const std::string& error() const { return error_; }
  void set_error(const std::string& message);
  /// Runs `action`, showing an Error it throws in the UI (and on stderr) instead.
  void reporting_errors(const std::function<void()>& action);
  void request_quit() { quit_requested_ = true; }

 private:
  /// open_mesh and open_look less the reporting: they throw Error.
  void load_mesh_file(const std::string& path);
  void load_look_file(const std::string& path);
  void frame();
  void draw_menu();
  void draw_capture_editor();
  void draw_status_bar(double frame_ms);
  void draw_modals();
  void handle_viewport_input();
  void handle_shortcuts();
  void rebuild_map_if_needed();
  void upload_preview(GLuint& texture, const Image& image);
  /// The view as a request for a picture of this size: the camera of view_, the look's light.
  PortraitRequest view_request(int width, int height) const;
  void commit_if_idle();
  void autosave_if_due();
  void remember_recent(const std::string& path);
  bool run_script_step();
  void take_screenshot(const std::string& path);

  StudioOptions options_;
  GLFWwindow* window_ = nullptr;
  StudioDocument doc_;
  UndoHistory history_;
  StudioDocument saved_;  ///< as last saved or opened, for the unsaved-changes prompt
  std::string look_path_;
  std::shared_ptr<const MeshData> mesh_;
  /// The layout: panels left and right, the menu bar above, the status bar below and the capture editor
  /// docked under the viewport, which fills what they leave, so the model always stays in view.
  static constexpr int kLeftPanel = 346, kRightPanel = 246, kMenuBar = 20, kStatusBar = 26;
  int capture_height_ = 0;              ///< the docked capture editor's height last frame (folded: its title)
  StudioLayout layout_, saved_layout_;  ///< the user's (the capture editor's open height), and as last stored
  bool remember_layout_ = true;         ///< not for scripted sessions, which see the same layout every time
  /// A mouse button is held, or a capture corner is being dragged: edits are still under way.
  bool dragging() const;
  void save_layout_if_changed();
  /// The mesh's portraits, in the window's context (destroyed before it). For meshes over
  /// kPreviewAboveFaces, a simplified stand-in is drawn by a second one while a mouse button is down
  /// (turning the view, dragging a capture triangle or a slider), so the viewport keeps up; the full mesh
  /// is drawn again on the first frame after the drag.
  std::unique_ptr<PortraitRenderer> portrait_ = std::make_unique<PortraitRenderer>(PortraitContext::caller),
                                    stand_in_portrait_ =
                                        std::make_unique<PortraitRenderer>(PortraitContext::caller);
  std::shared_ptr<const MeshData> stand_in_;  ///< none: the mesh is small enough to drag as it is
  bool drew_preview_ = false;                 ///< the last frame showed the stand-in
  SphereMap map_;
  std::uint64_t map_version_ = 0;  ///< counts the rebuilds of map_, so the portraits upload it once each
  RegionsBuilder
      regions_builder_;  // keeps its buffers, so rebuilding the map while dragging allocates nothing
  /// What the shown map was made from (the document less its mesh and its lines); none: build it anew.
  std::optional<StudioDocument> map_made_from_;
  Image art_;
  std::string art_loaded_, capture_opened_for_ = "-";
  LightnessRange art_lightness_;  ///< of art_, for placing new capture triangles
  GLuint map_preview_ = 0, art_preview_ = 0;
  ShadingPanelState shading_panel_;

  ViewState view_;
  glm::vec3 viewport_background_{0.956f, 0.933f, 0.902f};

  // The capture editor's interaction state.
  int selected_region_ = -1;
  int pending_points_ = 0;  ///< >0 while clicking the three corners of a new triangle
  glm::vec2 pending_[3]{};
  int drag_region_ = -1, drag_vertex_ = -1;
  bool drag_on_disk_ = false, drag_whole_ = false;
  glm::vec2 drag_last_{0.0f};

  std::string error_;
  bool show_error_ = false, quit_requested_ = false, confirm_quit_ = false, offer_recovery_ = false;
  std::optional<StudioDocument> recovered_;
  std::deque<std::string> recent_;
  std::string dialog_title_, dialog_path_;
  std::function<void(const std::string&)> dialog_action_;
  int export_size_[2] = {1600, 2000};
  std::chrono::steady_clock::time_point last_autosave_ = std::chrono::steady_clock::now();
  StudioDocument autosaved_;  ///< the document as last written to the recovery file
  std::vector<std::string> script_;
  std::size_t script_pos_ = 0;
  int frames_ = 0;
  double last_frame_ms_ = 0.0;
  int exit_code_ = 0;
};

}  // namespace airbrush::studio
