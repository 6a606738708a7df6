#include "studio_app.h"

#include <imgui.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/limits.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/part_rule_edit.h"
#include "airbrush/shading/regions.h"
#include "airbrush/vector/vector_file.h"

namespace airbrush::studio {
namespace {

bool interactive(const StudioOptions& o) {
  return o.screenshot.empty() && o.script.empty();
}

}  // namespace

StudioApp::StudioApp(const StudioOptions& options)
    : options_(options),
      window_(options.width, options.height, interactive(options)),
      // Scripted sessions see the same layout every time, and are offered no recovery.
      session_(options.recovery, interactive(options)),
      script_(options.script) {
  window_.on_drop = [this](const std::string& path, glm::vec2 at) { open_dropped(path, at); };
  window_.on_close = [this] { request_quit(); };
  // What the command line names must open: a bad one is an error, as the CLI's are, not an empty studio.
  if (!options.look.empty()) load_look_file(options.look);
  load_mesh_file(options.mesh);
  session_.opened(session_.look_path());
  if (auto recovered = session_.take_recovered()) dialogs_.offer_recovery(std::move(*recovered));
}

void StudioApp::reporting_errors(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    show_error(e.what());
  }
}

void StudioApp::open_mesh(const std::string& path) {
  reporting_errors([&] { load_mesh_file(path); });
}

void check_inputs(StudioOptions& options) {
  if (!options.look.empty()) {
    const Look look = load_look(options.look);
    if (look.source == ShadingSource::regions) load_regions_spec(look.regions_path);
  }
  options.preloaded = load_mesh_data(options.mesh);
  if (!options.script.empty()) ScriptRunner check(options.script);
  if (!options.screenshot.empty()) {
    const std::filesystem::path folder = std::filesystem::path(options.screenshot).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      throw Error(options.screenshot, "no such folder to save the screenshot in", Error::Kind::not_found);
  }
}

void StudioApp::load_mesh_file(const std::string& path) {
  // The command line's mesh was loaded before the window opened (check_inputs); any other is loaded here.
  std::shared_ptr<const MeshData> mesh = std::move(options_.preloaded);
  if (!mesh || path != options_.mesh) mesh = load_mesh_data(path);  // throws for a mesh of no faces
  viewport_.set_mesh(std::move(mesh));
  map_.invalidate();
  parts_panel_.selected.reset();
  session_.doc().mesh = path;
  if (path.rfind("builtin:", 0) != 0) session_.remember_recent(path);
}

void StudioApp::open_look(const std::string& path) {
  reporting_errors([&] { load_look_file(path); });
}

void StudioApp::load_look_file(const std::string& path) {
  StudioDocument opened = session_.doc();
  opened.look = load_look(path);
  if (opened.look.source == ShadingSource::regions) {
    const RegionsSpec spec = load_regions_spec(opened.look.regions_path);
    opened.regions = spec.regions;
    opened.art_path = spec.art_path;
  }
  apply_document(opened);
  session_.opened(path);
  session_.remember_recent(path);
}

void StudioApp::open_any(const std::string& path) {
  switch (file_kind(path)) {
    case FileKind::look:
      return open_look(path);
    case FileKind::image:
      return open_painting(path);
    case FileKind::mesh:
    case FileKind::unknown:  // the loader names what it cannot read
      return open_mesh(path);
  }
}

void StudioApp::open_painting(const std::string& path) {
  reporting_errors([&] {
    painting_.open(path);
    StudioDocument& doc = session_.doc();
    doc.art_path = path;
    if (doc.look.source == ShadingSource::image) doc.look.image_path = path;
    session_.remember_recent(path);
  });
}

void StudioApp::save_look_to(const std::string& path) {
  reporting_errors([&] {
    save_document_look(session_.doc(), path);
    session_.saved(path);
    session_.remember_recent(path);
  });
}

void StudioApp::save_map_to(const std::string& path) {
  reporting_errors([&] {
    const StudioDocument& doc = session_.doc();
    if (const MeshPart* part = selected_part()) {
      part_map_.update(look_of_part(doc.look, *part), doc.regions, painting_);
      write_image(part_map_.map().image, path);
      return;
    }
    map_.update(doc.look, doc.regions, painting_);
    write_image(map_.map().image, path);
  });
}

void StudioApp::export_render(const std::string& path, int width, int height) {
  reporting_errors([&] {
    if (width < 1 || height < 1 || width > kMaxRenderSide || height > kMaxRenderSide ||
        static_cast<long long>(width) * height > kMaxRenderPixels)
      throw Error(path, "the size must be 1.." + std::to_string(kMaxRenderSide) + " a side and at most " +
                            std::to_string(kMaxRenderPixels / 1000000) + " megapixels");
    const Look& look = session_.doc().look;
    PortraitRenderer& portrait = viewport_.portrait();
    if (is_vector_path(path)) {  // the strokes as paths over the shaded picture, as `render -o X.svg` does
      write_vector_file(portrait.render_vector(viewport_.mesh(), look, viewport_.request(width, height),
                                               VectorOptions{}, map_.given()),
                        path);
      return;
    }
    write_image(portrait.render(viewport_.mesh(), look, viewport_.request(width, height), map_.given()),
                path);
  });
}

void StudioApp::record_turntable(const std::string& path, int frames, int width, int height) {
  reporting_errors([&] {
    if (recording()) throw Error(path, "a turntable is being recorded already (" + recording_->path() + ")");
    if (width < 1 || height < 1 || width > kMaxRenderSide || height > kMaxRenderSide ||
        static_cast<long long>(width) * height > kMaxRenderPixels)
      throw Error(path, "the size must be 1.." + std::to_string(kMaxRenderSide) + " a side and at most " +
                            std::to_string(kMaxRenderPixels / 1000000) + " megapixels");
    recording_.reset();
    // The view as the viewport draws it: its mesh, look and map, copied for the recording's own thread.
    recording_ = std::make_unique<TurntableRecording>(
        viewport_.mesh(), session_.doc().look, viewport_.request(width, height), map_.map(), path, frames);
    recording_reported_ = false;
  });
}

void StudioApp::apply_document(const StudioDocument& doc) {
  StudioDocument& current = session_.doc();
  const std::string loaded_mesh = current.mesh;  // load_mesh_file sets the mesh only once it has loaded
  current = doc;
  if (current.mesh != loaded_mesh) {
    const std::string wanted = current.mesh;
    current.mesh = loaded_mesh;
    open_mesh(wanted);  // on failure the error is shown and the loaded mesh stays the document's
  }
  if (!current.art_path.empty() && current.art_path != painting_.path) open_painting(current.art_path);
}

void StudioApp::undo() {
  apply_document(session_.undo());
}

void StudioApp::redo() {
  apply_document(session_.redo());
}

void StudioApp::add_region(const std::array<glm::vec2, 3>& source) {
  capture_.add_region(session_.doc(), painting_, source);
}

void StudioApp::save_screenshot(const std::string& path) {
  reporting_errors([&] { write_image(window_.read_pixels(), path); });
}

bool StudioApp::busy() const {
  return ImGui::IsAnyMouseDown() || capture_.dragging();
}

void StudioApp::draw_viewport(const ScreenLayout& layout) {
  try {
    viewport_.draw(session_.doc().look, map_.given(), layout.viewport, static_cast<int>(layout.window_height),
                   busy());
    viewport_error_.clear();
  } catch (const Error& e) {
    // Once, not every frame: the viewport stays empty until the look or the mesh changes.
    if (viewport_error_ != e.what()) show_error(e.what());
    viewport_error_ = e.what();
  }
}

void StudioApp::frame() {
  const auto t0 = std::chrono::steady_clock::now();
  window_.begin_frame();
  StudioDocument& doc = session_.doc();
  // Switching to the image source uses the painting already open; with none yet, a neutral map waits for one.
  if (doc.look.source == ShadingSource::image && doc.look.image_path.empty() && !painting_.empty())
    doc.look.image_path = painting_.path;
  reporting_errors([&] { map_.update(doc.look, doc.regions, painting_); });
  const glm::ivec2 size = window_.size();
  const ScreenLayout layout = ScreenLayout::of(float(size.x), float(size.y), capture_.height());
  draw_viewport(layout);
  draw_menu();
  draw_panels(layout);
  capture_.draw(doc, painting_, map_.texture(), layout, session_.layout);
  if (recording_ && recording_->finished() && !recording_reported_) {
    recording_reported_ = true;
    if (!recording_->error().empty()) show_error(recording_->error());
  }
  draw_status_bar(layout);
  dialogs_.draw(dialog_actions());
  handle_shortcuts();
  if (const auto at = viewport_.handle_mouse()) click(*at);
  window_.end_frame();
  if (!busy()) session_.commit();
  session_.store_layout_if_changed(busy());
  session_.autosave_if_due();
  last_frame_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int StudioApp::run() {
  while (true) {
    frame();
    ++frames_;
    if (!options_.screenshot.empty() && frames_ == 4) {
      save_screenshot(options_.screenshot);
      break;
    }
    if (script_.active() && !script_.step(*this)) break;
    window_.present();
    if (quit_requested_ && !dialogs_.confirming_quit()) {
      if (!session_.unsaved()) break;
      dialogs_.confirm_quit();  // the prompt asks; its answers end the loop or carry on
    }
    if (window_.closing()) break;
  }
  // A clean exit leaves no recovery file; a crash leaves the last autosave.
  if (!script_.active() || exit_code_ == 0) session_.end_cleanly();
  return exit_code_;
}

}  // namespace airbrush::studio
