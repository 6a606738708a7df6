// What `airbrush render` takes on its command line, as given, and the one place its options are
// registered: `render`, each line of a `batch` jobs file and the fuzz target of the jobs parser go through
// it. No GL: render_job.h checks these and renders them.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "mesh_options.h"
#include "sequence_options.h"
#include "view_options.h"

namespace airbrush::cli {

/// render's options as given, before any checking (the sequence's among them).
struct RenderOptions : SequenceOptions {
  MeshOptions mesh;
  std::string look, matcap;
  ViewOptions view;
  std::string line_method = "strokes", background, color, out = "portrait.png";
  // The --vector-* options are unset ("", false, negative) until given, so that a drawing's options given
  // for an image are an error; check_render_job fills in their defaults (embed, outline, 1.5).
  std::string vector_shading, vector_strokes;
  bool no_lines = false, no_blur = false, stats = false, profile = false, bare = false, vector_hidden = false;
  float vector_merge = -1.0f, vector_soften = -1.0f;
  int video_crf = -1;  ///< video output; unset (negative) until given
  int repeat = 0;
};

/// Registers render's positional mesh and its options on `cmd`, bound to `o`. `render` and each job of
/// `batch` parse through it, so both take exactly the same options.
void add_render_options(CLI::App& cmd, RenderOptions& o);

}  // namespace airbrush::cli
