#include "studio_app.h"

#include <epoxy/gl.h>
// epoxy provides the GL declarations; GLFW must not include its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <glm/geometric.hpp>

#include "airbrush/core/atomic_file.h"
#include "airbrush/core/error.h"
#include "airbrush/core/file_kind.h"
#include "airbrush/core/json_object.h"
#include "airbrush/core/limits.h"
#include "airbrush/core/user_folders.h"
#include "airbrush/geometry/load_mesh.h"
#include "airbrush/geometry/simplify.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/image/srgb8.h"
#include "airbrush/look/look_map.h"
#include "airbrush/shading/region_placement.h"
#include "airbrush/shading/regions_builder.h"
#include "airbrush/vector/vector_file.h"

namespace airbrush::studio {
namespace {

namespace fs = std::filesystem;

std::string recent_path() {
  return user_config_dir() + "/recent.json";
}
std::string layout_path() {
  return user_config_dir() + "/studio_layout.json";
}

// Meshes over this many faces get a stand-in of kPreviewFaces for drags: on llvmpipe a frame costs about
// 0.8 ms per thousand faces, so the dragon's 871k take 0.7 s and its stand-in under 0.1 s.
constexpr std::size_t kPreviewAboveFaces = 200000, kPreviewFaces = 60000;

StudioApp* app_of(GLFWwindow* w) {
  return static_cast<StudioApp*>(glfwGetWindowUserPointer(w));
}

}  // namespace

StudioApp::StudioApp(const StudioOptions& options) : options_(options), history_(StudioDocument{}) {
  glfwSetErrorCallback([](int, const char* what) { std::cerr << "airbrush-studio: GLFW: " << what << "\n"; });
  if (!glfwInit())
    throw Error("airbrush-studio", "cannot open a window (is DISPLAY set? try xvfb-run)",
                Error::Kind::internal);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  window_ = glfwCreateWindow(options.width, options.height, "airbrush studio", nullptr, nullptr);
  if (!window_) throw Error("airbrush-studio", "cannot create an OpenGL 3.3 window", Error::Kind::internal);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.screenshot.empty() && options.script.empty() ? 1 : 0);
  glfwSetWindowUserPointer(window_, this);
  glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) {
      app_of(w)->open_any(paths[i]);
    }
  });
  glfwSetWindowCloseCallback(window_, [](GLFWwindow* w) {
    glfwSetWindowShouldClose(w, GLFW_FALSE);
    app_of(w)->request_quit();
  });

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // a fixed layout: scripts and screenshots see the same UI every time
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");

  if (fs::exists(recent_path())) {
    try {
      for (const auto& p : read_json_file(recent_path(), "the recent files"))
        recent_.push_back(p.get<std::string>());
    } catch (const std::exception&) {
      // A damaged list of recent files is no reason not to start: it is rewritten on the next open.
    }
  }
  remember_layout_ = options.script.empty() && options.screenshot.empty();
  if (remember_layout_) layout_ = saved_layout_ = read_layout(layout_path());
  // What the command line names must open: a bad one is an error, as the CLI's are, not an empty studio.
  if (!options.look.empty()) load_look_file(options.look);
  load_mesh_file(options.mesh);
  saved_ = doc_;
  history_.reset(doc_);
  autosaved_ = doc_;
  if (options.script.empty() && options.screenshot.empty()) {
    recovered_ = read_recovery(options.recovery);
    offer_recovery_ = recovered_.has_value() && !(*recovered_ == doc_);
  }
  if (!options.script.empty()) {
    std::ifstream in(options.script);
    if (!in) throw Error(options.script, "cannot read the script");
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') script_.push_back(line);
  }
}

StudioApp::~StudioApp() {
  portrait_.reset();  // in the window's context
  stand_in_portrait_.reset();
  glDeleteTextures(1, &map_preview_);
  glDeleteTextures(1, &art_preview_);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void StudioApp::reporting_errors(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    set_error(e.what());
  }
}

void StudioApp::set_error(const std::string& message) {
  error_ = message;
  show_error_ = true;
  std::cerr << "airbrush-studio: " << message << "\n";
}

void StudioApp::remember_recent(const std::string& path) {
  std::error_code ec;
  const std::string full = path.rfind("builtin:", 0) == 0 ? path : fs::absolute(path, ec).string();
  std::erase(recent_, full);
  recent_.push_front(full);
  while (recent_.size() > 10) recent_.pop_back();
  try {
    fs::create_directories(fs::path(recent_path()).parent_path());
    write_file_atomically(recent_path(),
                          nlohmann::json(std::vector<std::string>(recent_.begin(), recent_.end())).dump(1));
  } catch (const std::exception&) {
    // Recent files are a convenience; failing to store them is not worth a message.
  }
}

bool StudioApp::dragging() const {
  return ImGui::IsAnyMouseDown() || drag_region_ >= 0;
}

void StudioApp::save_layout_if_changed() {
  if (!remember_layout_ || layout_ == saved_layout_ || dragging()) return;
  saved_layout_ = layout_;
  try {
    write_layout(layout_, layout_path());
  } catch (const std::exception&) {
    // The layout is a convenience; failing to store it is not worth a message.
  }
}

void StudioApp::open_mesh(const std::string& path) {
  reporting_errors([&] { load_mesh_file(path); });
}

void StudioApp::load_mesh_file(const std::string& path) {
  mesh_ = load_mesh_data(path);  // throws for a mesh whose every face is degenerate
  stand_in_.reset();
  if (mesh_->topology().face_count() > kPreviewAboveFaces)
    stand_in_ = make_mesh_data(build_topology(simplified_mesh(mesh_->topology(), kPreviewFaces)));
  map_made_from_.reset();
  doc_.mesh = path;
  view_.frame_all();
  if (path.rfind("builtin:", 0) != 0) remember_recent(path);
}

void StudioApp::open_look(const std::string& path) {
  reporting_errors([&] { load_look_file(path); });
}

void StudioApp::load_look_file(const std::string& path) {
  StudioDocument opened = doc_;
  opened.look = load_look(path);
  if (opened.look.source == ShadingSource::regions) {
    const RegionsSpec spec = load_regions_spec(opened.look.regions_path);
    opened.regions = spec.regions;
    opened.art_path = spec.art_path;
  }
  apply_document(opened);
  look_path_ = path;
  history_.reset(doc_);
  saved_ = doc_;
  remember_recent(path);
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
    art_ = read_image(path);
    art_loaded_ = path;
    art_lightness_ = lightness_range(art_);
    doc_.art_path = path;
    upload_preview(art_preview_, art_);
    if (doc_.look.source == ShadingSource::image) doc_.look.image_path = path;
    remember_recent(path);
  });
}

void StudioApp::save_look_to(const std::string& path) {
  reporting_errors([&] {
    save_document_look(doc_, path);
    look_path_ = path;
    saved_ = doc_;
    remember_recent(path);
  });
}

void StudioApp::save_map_to(const std::string& path) {
  reporting_errors([&] {
    rebuild_map_if_needed();
    write_image(map_.image, path);
  });
}

void StudioApp::export_render(const std::string& path, int width, int height) {
  reporting_errors([&] {
    if (width < 1 || height < 1 || width > kMaxRenderSide || height > kMaxRenderSide ||
        static_cast<long long>(width) * height > kMaxRenderPixels)
      throw Error(path, "the size must be 1.." + std::to_string(kMaxRenderSide) + " a side and at most " +
                            std::to_string(kMaxRenderPixels / 1000000) + " megapixels");
    if (is_vector_path(path)) {  // the strokes as paths over the shaded picture, as `render -o X.svg` does
      write_vector_file(portrait_->render_vector(mesh_, doc_.look, view_request(width, height),
                                                 VectorOptions{}, true, {map_, map_version_}),
                        path);
      return;
    }
    write_image(portrait_->render(mesh_, doc_.look, view_request(width, height), {map_, map_version_}), path);
  });
}

void StudioApp::apply_document(const StudioDocument& doc) {
  const std::string loaded_mesh = doc_.mesh;  // open_mesh sets doc_.mesh only once a mesh has loaded
  doc_ = doc;
  if (doc_.mesh != loaded_mesh) {
    const std::string wanted = doc_.mesh;
    doc_.mesh = loaded_mesh;
    open_mesh(wanted);  // on failure the error is shown and the loaded mesh stays the document's
  }
  if (!doc_.art_path.empty() && doc_.art_path != art_loaded_) open_painting(doc_.art_path);
}

void StudioApp::undo() {
  apply_document(history_.undo());
}

void StudioApp::redo() {
  apply_document(history_.redo());
}

void StudioApp::upload_preview(GLuint& texture, const Image& image) {
  std::vector<std::uint8_t> px(image.pixels.size() * 4);
  pack_srgb8(image, px.data());
  if (!texture) glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

void StudioApp::rebuild_map_if_needed() {
  // Compared field by field, not serialized: this runs every frame.
  StudioDocument inputs = doc_;
  inputs.mesh.clear();
  inputs.look = map_inputs(doc_.look);
  if (map_made_from_ == inputs) return;
  map_made_from_ = std::move(inputs);
  // Switching to the image source uses the painting already open; with none yet, a neutral map waits for one.
  if (doc_.look.source == ShadingSource::image && doc_.look.image_path.empty() && !art_loaded_.empty())
    doc_.look.image_path = art_loaded_;
  try {
    if (doc_.look.source == ShadingSource::image && doc_.look.image_path.empty()) {
      map_ =
          make_sphere_map(64, doc_.look.parameterization, [](const glm::vec3&) { return glm::vec3(0.5f); });
    } else if (doc_.look.source == ShadingSource::regions) {
      if (art_.empty() || doc_.regions.empty()) {
        map_ =
            make_sphere_map(64, doc_.look.parameterization, [](const glm::vec3&) { return glm::vec3(0.5f); });
      } else {
        regions_builder_.build(art_, doc_.regions, doc_.look.map_size, doc_.look.parameterization, map_);
        apply_post(map_, doc_.look.post, glm::normalize(doc_.look.light));
      }
    } else {
      map_ = build_map(doc_.look);
    }
  } catch (const Error& e) {
    set_error(e.what());
    map_ =
        make_sphere_map(64, Parameterization::orthographic, [](const glm::vec3&) { return glm::vec3(0.5f); });
  }
  ++map_version_;
  upload_preview(map_preview_, map_.image);
}

PortraitRequest StudioApp::view_request(int width, int height) const {
  const BoundingSphere& sphere = mesh_->bounds();
  PortraitRequest request;
  request.width = std::max(width, 1), request.height = std::max(height, 1);
  CameraParams& cp = request.camera;
  cp.orthographic = view_.orthographic;
  cp.view_dir = view_.rotation * glm::vec3(0, 0, -1);
  cp.up = view_.rotation * glm::vec3(0, 1, 0);
  cp.margin = (1.0f + CameraParams{}.margin) / view_.zoom - 1.0f;
  const glm::vec3 right = view_.rotation * glm::vec3(1, 0, 0);
  cp.target = sphere.center + sphere.radius * (view_.pan.x * right + view_.pan.y * cp.up);
  request.framed_to = mesh_->frame_bounds();  // the stand-in as its mesh
  request.method = view_.line_method;
  return request;
}

void StudioApp::commit_if_idle() {
  if (dragging()) return;
  history_.commit(doc_);
}

void StudioApp::autosave_if_due() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_autosave_ < std::chrono::seconds(5)) return;
  last_autosave_ = now;
  if (doc_ == autosaved_) return;
  try {
    write_recovery(doc_, options_.recovery);
    autosaved_ = doc_;
  } catch (const std::exception&) {
    // A failed autosave must not interrupt the user; the next one tries again.
  }
}

void StudioApp::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false)) io.KeyShift ? redo() : undo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y, false)) redo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_S, false) && !look_path_.empty()) save_look_to(look_path_);
  if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_F, false)) view_.frame_all();
}

void StudioApp::handle_viewport_input() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
  int w = 1, h = 1;
  glfwGetFramebufferSize(window_, &w, &h);
  if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && glm::length(delta) > 0.0f) {
    // Trackball: turn about the screen axis perpendicular to the drag.
    const float angle = glm::length(delta) / static_cast<float>(std::min(w, h)) * 3.14159f;
    const glm::vec3 axis = glm::normalize(glm::vec3(-delta.y, -delta.x, 0.0f));
    view_.rotation = glm::normalize(view_.rotation * glm::angleAxis(angle, axis));
  }
  if (ImGui::IsMouseDown(ImGuiMouseButton_Right))
    view_.pan += glm::vec2(-delta.x, delta.y) * (2.0f / std::min(w, h)) / view_.zoom;
  if (io.MouseWheel != 0.0f) view_.zoom = std::clamp(view_.zoom * std::pow(1.1f, io.MouseWheel), 0.1f, 20.0f);
}

void StudioApp::take_screenshot(const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &px[(std::size_t(h - 1 - y) * w + x) * 4];
      img.at(x, y) = {srgb_to_linear(p[0] / 255.0f), srgb_to_linear(p[1] / 255.0f),
                      srgb_to_linear(p[2] / 255.0f), 1.0f};
    }
  write_image(img, path);
}

void StudioApp::frame() {
  const auto t0 = std::chrono::steady_clock::now();
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();

  rebuild_map_if_needed();
  // While a button is held, the stand-in (if the mesh has one); the full mesh on the frame after.
  drew_preview_ = stand_in_ && dragging();
  int w = 1, h = 1;
  glfwGetFramebufferSize(window_, &w, &h);
  // The viewport: between the left panels and the view panel, under the menu bar, over the status bar.
  glClearColor(0.93f, 0.91f, 0.88f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Before the capture editor's first frame, its folded height: its title bar.
  if (capture_height_ == 0) capture_height_ = static_cast<int>(ImGui::GetFrameHeight());
  const int vx = kLeftPanel, vy = kStatusBar + capture_height_,
            vw = std::max(w - kLeftPanel - kRightPanel, 16), vh = std::max(h - kMenuBar - vy, 16);
  (drew_preview_ ? *stand_in_portrait_ : *portrait_)
      .render_to(drew_preview_ ? stand_in_ : mesh_, doc_.look, view_request(vw, vh), 0, vx, vy,
                 viewport_background_, {map_, map_version_});

  draw_menu();
  shading_panel(doc_, shading_panel_, {&art_, art_loaded_, art_preview_, map_preview_});
  lines_panel(doc_.look, view_.line_method);
  view_panel(doc_.look, view_, viewport_background_, static_cast<float>(w));
  draw_capture_editor();
  draw_status_bar(last_frame_ms_);
  draw_modals();
  handle_shortcuts();
  handle_viewport_input();

  ImGui::Render();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, w, h);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  commit_if_idle();
  save_layout_if_changed();
  autosave_if_due();
  last_frame_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int StudioApp::run() {
  while (true) {
    frame();
    ++frames_;
    if (!options_.screenshot.empty() && frames_ == 4) {
      take_screenshot(options_.screenshot);
      break;
    }
    if (!script_.empty() && !run_script_step()) break;
    glfwSwapBuffers(window_);
    if (quit_requested_ && !confirm_quit_) {
      if (doc_ == saved_) break;
      confirm_quit_ = true;  // the modal asks; its buttons end the loop
    }
    if (glfwWindowShouldClose(window_)) break;
  }
  // A clean exit leaves no recovery file; a crash leaves the last autosave.
  std::error_code ec;
  if (options_.script.empty() || exit_code_ == 0) fs::remove(options_.recovery, ec);
  return exit_code_;
}

}  // namespace airbrush::studio
