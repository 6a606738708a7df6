#include "render_options.h"

#include "cli_common.h"

namespace airbrush::cli {

void add_render_options(CLI::App& cmd, RenderOptions& o) {
  add_mesh_options(cmd, o.mesh);
  cmd.add_option("--look", o.look, "The look (JSON; see 'airbrush look --default')");
  cmd.add_option("--matcap", o.matcap,
                 "Shade with this image as an orthographic lit sphere (overrides the look)");
  add_view_options(cmd, o.view);
  cmd.add_flag("--no-lines", o.no_lines, "Draw no lines");
  cmd.add_flag("--no-blur", o.no_blur, "Skip the image-space blur");
  cmd.add_option("--line-method", o.line_method,
                 "Line method: strokes (chained, tapered; every kind), cpu (edge by edge), stencil "
                 "(polygonal silhouettes only) or geometry (silhouettes, boundaries and creases on the GPU)")
      ->capture_default_str();
  cmd.add_option("--background", o.background, "Background #rrggbb or transparent (default: the look's)");
  cmd.add_option(
         "--color", o.color,
         "The surface's color (the look's \"color\"; part rules with their own keep theirs): #rrggbb, "
         "monk-1 .. monk-10, vertex (the mesh's vertex colors) or texture (its base color texture)")
      ->type_name("COLOR");
  add_sequence_options(cmd, o, " to OUT_0000.png ... (or one video)");
  cmd.add_option("--repeat", o.repeat, "With --stats: render N frames after a warm-up")
      ->check(CLI::Range(1, 100000));
  cmd.add_flag("--stats", o.stats, "Print timing JSON (frame_ms_median) on stdout");
  cmd.add_flag("--profile", o.profile,
               "With --stats: time each pass of the frame too (passes_ms, medians; a glFinish after each "
               "pass, so the frame is a little slower)");
  cmd.add_flag("--bare", o.bare,
               "The floor: the same geometry, one constant color, depth test, nothing else");
  add_defaulted(cmd, "-o,--output", o.out,
                "Output: an image (.png sRGB, .exr linear), a drawing (.svg with a layer per line kind, "
                ".pdf) or, for a turntable, a video (.mp4 H.264, .webm VP9, .gif)");
  cmd.add_option("--vector-shading", o.vector_shading,
                 "SVG/PDF: embed (the shaded picture under the lines, as a PNG; the default), none (lines "
                 "alone), fills (the figure as closed regions split by its contours and parts, each of its "
                 "mean color) or tones[:N] (each region in bands of N tones, default 8): paths to recolor")
      ->type_name("MODE");
  cmd.add_option("--vector-strokes", o.vector_strokes,
                 "SVG/PDF: outline (filled, tapered outlines, as rendered; the default) or centerline "
                 "(polylines with a width, merged end to end and ordered for pen plotters)");
  cmd.add_flag("--vector-hidden", o.vector_hidden,
               "SVG/PDF: add the hidden lines, dashed, in a layer of their own");
  cmd.add_option("--vector-merge", o.vector_merge,
                 "SVG/PDF with --vector-strokes centerline: join strokes whose ends are this close, pixels "
                 "(default: 1.5)")
      ->check(CLI::Range(0.0f, 100.0f));
  cmd.add_option(
         "--fps", o.fps,
         "Frames per second of a video (.mp4, .webm, .gif), or of a camera path's or an animation's sampling "
         "(default 24)")
      ->check(CLI::Range(1, 240));
  cmd.add_option("--video-crf", o.video_crf,
                 "Video: constant rate factor as ffmpeg's -crf, lower is better and larger (H.264 0-51, "
                 "default 20; VP9 0-63, default 31)")
      ->check(CLI::Range(0, 63));
  cmd.add_option("--vector-soften", o.vector_soften,
                 "SVG with --vector-shading tones: blur the tone bands by this many pixels (a filter that "
                 "stays editable), so that they read as airbrush")
      ->check(CLI::Range(0.0f, 20.0f));
}

}  // namespace airbrush::cli
