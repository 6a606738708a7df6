#include "view_options.h"

#include "airbrush/core/error.h"
#include "cli_common.h"
#include "cli_parse.h"

namespace airbrush::cli {

std::string ViewOptions::default_size() {
  const ViewRequest defaults;
  return std::to_string(defaults.width) + "x" + std::to_string(defaults.height);
}

void add_view_options(CLI::App& cmd, ViewOptions& o) {
  add_defaulted(cmd, "--size", o.size, "Image size WxH");
  cmd.add_flag("--ortho", o.ortho, "Orthographic projection (default: perspective)");
  add_defaulted(cmd, "--fov", o.fov, "Perspective field of view across the shorter side, degrees (1 to 170)");
  auto* vd = cmd.add_option("--view-dir", o.view_dir,
                            "The direction the camera looks, X,Y,Z; it backs off along it until the mesh "
                            "fills the frame (default 0,0,-1)");
  auto* eye = cmd.add_option("--eye", o.eye, "The eye point X,Y,Z, looking at --target");
  vd->excludes(eye);
  cmd.add_option("--target", o.target, "The point looked at (default: the centre of the bounding box)");
  cmd.add_option("--up", o.up, "The up direction (default 0,1,0)");
  add_defaulted(cmd, "--framing", o.framing,
                "fit (what is shown fills the frame less the margin) or sphere (its bounding sphere does, as "
                "before airbrush 0.2)");
  add_defaulted(cmd, "--margin", o.margin, "Room around what is framed, a fraction of its size (0 to 10)");
  cmd.add_option("--light", o.light,
                 "Direction towards the key light in eye space X,Y,Z (x right, y up, z towards the viewer; "
                 "default: the look's, upper left front)");
}

ViewRequest view_request(const ViewOptions& o) {
  ViewRequest r;
  std::tie(r.width, r.height) = parse_size(o.size);
  CameraParams& c = r.camera;
  c.orthographic = o.ortho;
  c.fov_degrees = o.fov;
  c.margin = o.margin;
  c.framing =
      parse_field("framing", [&](const std::string& key) { return kFramingNames.parse(o.framing, key); });
  if (!o.view_dir.empty()) c.view_dir = parse_vec3(o.view_dir, "view_dir");
  if (!o.eye.empty()) c.eye = parse_vec3(o.eye, "eye");
  if (!o.target.empty()) c.target = parse_vec3(o.target, "target");
  if (!o.up.empty()) c.up = parse_vec3(o.up, "up");
  if (!o.light.empty()) r.light = parse_vec3(o.light, "light");
  return checked(r);
}

}  // namespace airbrush::cli
