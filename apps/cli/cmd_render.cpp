// airbrush render [MESH] [options] -o OUT: the main job, a mesh rendered as an air-brushed portrait.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "airbrush/core/error.h"
#include "airbrush/image/color.h"
#include "airbrush/image/image_io.h"
#include "airbrush/look/look_map.h"
#include "airbrush/render/gl_context.h"
#include "airbrush/render/renderer.h"
#include "cli_common.h"
#include "progress.h"

namespace airbrush::cli {
namespace {

struct RenderOptions {
  std::string mesh = "builtin:head", look, matcap, size = "1024x1280", view_dir, eye, target, up, light;
  std::string line_method = "cpu", background, out = "portrait.png";
  bool ortho = false, no_lines = false, no_blur = false, stats = false, bare = false,
       keep_orientation = false;
  float fov = 30.0f, margin = -1.0f;
  int turntable = 0, repeat = 0;
};

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t a = 0, b = 0;
    const int w = std::stoi(text.substr(0, x), &a), h = std::stoi(text.substr(x + 1), &b);
    if (a != x || b != text.size() - x - 1 || w < 1 || h < 1 || w > 16384 || h > 16384)
      throw std::invalid_argument("range");
    return {w, h};
  } catch (const std::exception&) {
    throw Error("--size", "expected WxH from 1x1 to 16384x16384, got '" + text + "'");
  }
}

std::string frame_path(const std::string& out, int i) {
  const std::filesystem::path p(out);
  char index[16];
  std::snprintf(index, sizeof index, "_%04d", i);
  return (p.parent_path() / (p.stem().string() + index + p.extension().string())).string();
}

void run_render(const RenderOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  Look look = o.look.empty() ? default_look() : load_look(o.look);
  if (!o.matcap.empty()) {
    look.source = ShadingSource::image;
    look.image_path = o.matcap;
    look.image_circle.reset();
  }
  if (!o.background.empty())
    look.background = o.background == "transparent"
                          ? std::nullopt
                          : std::optional<glm::vec3>(parse_hex_color(o.background, "--background"));
  std::optional<glm::vec3> light;
  if (!o.light.empty()) {
    light = parse_vec3(o.light, "--light");
    if (glm::length(*light) == 0.0f) throw Error("--light", "must not be zero");
    light = glm::normalize(*light);
  }
  const auto [width, height] = parse_size(o.size);
  const LineMethod method = parse_line_method(o.line_method, "--line-method");

  LoadedMesh loaded = load_topology(o.mesh, {o.keep_orientation});
  auto topology = std::make_shared<const MeshTopology>(std::move(loaded.topology));
  // With --matcap the image is a standard orthographic matcap; the map keeps its own texels where it can.
  const SphereMap map = build_map(look, light);

  const BoundingSphere sphere = bounding_sphere(topology->positions);
  CameraParams cp;
  cp.orthographic = o.ortho;
  cp.fov_degrees = o.fov;
  if (o.margin >= 0.0f) cp.margin = o.margin;
  if (!o.view_dir.empty()) cp.view_dir = parse_vec3(o.view_dir, "--view-dir");
  if (!o.eye.empty()) cp.eye = parse_vec3(o.eye, "--eye");
  if (!o.target.empty()) cp.target = parse_vec3(o.target, "--target");
  if (!o.up.empty()) cp.up = parse_vec3(o.up, "--up");

  auto gl = HeadlessGl::create();
  Renderer renderer(topology);
  renderer.set_map(map);
  renderer.set_look(look);
  FrameSettings frame;
  frame.light_eye = light.value_or(glm::normalize(look.palette.light));
  frame.lines = !o.no_lines;
  frame.blur = !o.no_blur;
  frame.bare = o.bare;
  frame.method = method;
  frame.camera = frame_camera(cp, sphere, width, height);

  if (o.stats || o.repeat > 0) {
    const int n = std::max(o.repeat, 1);
    renderer.render(frame);  // warm-up: shader compilation, uploads
    std::vector<double> times;
    Image last;
    for (int i = 0; i < n; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      last = renderer.render(frame);
      times.push_back(ms_since(t0));
    }
    if (!o.out.empty() && o.out != "-") write_image(last, o.out);
    nlohmann::json j = {{"frame_ms_median", median(times)},
                        {"frames", n},
                        {"width", width},
                        {"height", height},
                        {"triangles", topology->face_count()},
                        {"lines", renderer.stats().lines_drawn},
                        {"line_segments", renderer.stats().segments_drawn},
                        {"line_method", line_method_name(method)},
                        {"bare", o.bare},
                        {"gl", gl->description()}};
    print_json(j);
    return;
  }
  if (o.turntable > 0) {
    Progress progress("turntable", o.turntable);
    for (int i = 0; i < o.turntable; ++i) {
      CameraParams turn = cp;
      const float angle = 360.0f * static_cast<float>(i) / static_cast<float>(o.turntable);
      const glm::mat4 rot = glm::rotate(glm::mat4(1.0f), glm::radians(angle), glm::normalize(cp.up));
      turn.view_dir = glm::vec3(rot * glm::vec4(cp.view_dir, 0.0f));
      if (cp.eye) turn.eye = sphere.center + glm::vec3(rot * glm::vec4(*cp.eye - sphere.center, 0.0f));
      frame.camera = frame_camera(turn, sphere, width, height);
      write_image(renderer.render(frame), frame_path(o.out, i));
      progress.step();
    }
    std::cerr << "airbrush: wrote " << o.turntable << " frames " << frame_path(o.out, 0) << " .. "
              << frame_path(o.out, o.turntable - 1) << " (" << static_cast<int>(ms_since(start)) << " ms)\n";
    return;
  }
  write_image(renderer.render(frame), o.out);
  std::cerr << "airbrush: wrote " << o.out << " (" << width << "x" << height << ", " << topology->face_count()
            << " triangles, " << renderer.stats().lines_drawn << " lines, "
            << static_cast<int>(ms_since(start)) << " ms)\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd =
      app.add_subcommand("render", "Render a mesh as an air-brushed portrait (headless; PNG or EXR)");
  cmd->add_option("mesh", o->mesh, "Mesh file or builtin:NAME")->capture_default_str();
  cmd->add_option("--look", o->look, "The look (JSON; see 'airbrush look --default')");
  cmd->add_option("--matcap", o->matcap,
                  "Shade with this image as an orthographic lit sphere (overrides the look)");
  cmd->add_option("--size", o->size, "Image size WxH")->capture_default_str();
  cmd->add_flag("--ortho", o->ortho, "Orthographic projection");
  cmd->add_option("--fov", o->fov, "Perspective field of view across the shorter side, degrees")
      ->check(CLI::Range(1.0f, 170.0f))
      ->capture_default_str();
  auto* vd =
      cmd->add_option("--view-dir", o->view_dir, "The direction the camera looks, X,Y,Z (default 0,0,-1)");
  auto* eye = cmd->add_option("--eye", o->eye, "The eye point X,Y,Z (looking at --target)");
  vd->excludes(eye);
  cmd->add_option("--target", o->target, "The point looked at (default: the centre of the bounding box)");
  cmd->add_option("--up", o->up, "The up direction (default 0,1,0)");
  cmd->add_option("--margin", o->margin,
                  "Room around the bounding sphere, a fraction of its radius (default 0.15)")
      ->check(CLI::Range(0.0f, 10.0f));
  cmd->add_option("--light", o->light,
                  "Direction towards the light in eye space X,Y,Z (default: upper left front)");
  cmd->add_flag("--no-lines", o->no_lines, "Draw no lines");
  cmd->add_flag("--no-blur", o->no_blur, "Skip the image-space blur");
  cmd->add_option("--line-method", o->line_method, "Line method: cpu, stencil or geometry")
      ->capture_default_str();
  cmd->add_option("--background", o->background, "Background #rrggbb or transparent (default: the look's)");
  cmd->add_option("--turntable", o->turntable, "Render N frames around the vertical axis to OUT_0000.png ...")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--repeat", o->repeat, "With --stats: render N frames after a warm-up")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--stats", o->stats, "Print timing JSON (frame_ms_median) on stdout");
  cmd->add_flag("--bare", o->bare,
                "The floor: the same geometry, one constant color, depth test, nothing else");
  cmd->add_flag("--keep-orientation", o->keep_orientation, "Do not re-orient faces consistently");
  cmd->add_option("-o,--output", o->out, "Output image (.png sRGB, or .exr linear)")->capture_default_str();
  cmd->callback([o] { run_render(*o); });
}

}  // namespace airbrush::cli
