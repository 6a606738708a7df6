// airbrush look (--default | --check LOOK.json) [-o OUT]
#include <iostream>
#include <memory>

#include "airbrush/core/error.h"
#include "airbrush/look/look.h"
#include "airbrush/look/look_map.h"
#include "airbrush/look/stroke_texture.h"
#include "cli_common.h"

namespace airbrush::cli {

void add_look_command(CLI::App& app) {
  struct Options {
    bool print_default = false;
    std::string check, out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("look", "Print the default look, or check a look file (strict JSON validation)");
  auto* def = cmd->add_flag("--default", opt->print_default, "Print the default look as JSON");
  auto* check =
      cmd->add_option("--check", opt->check, "Validate LOOK.json and print it with every key filled in");
  def->excludes(check);
  cmd->add_option("-o,--output", opt->out, "Write the JSON to this file (atomically) instead of stdout");
  cmd->callback([opt] {
    if (!opt->print_default && opt->check.empty()) throw Error("look", "give --default or --check LOOK.json");
    const Look look = opt->print_default ? default_look() : load_look(opt->check);
    // Build its map too, so that --check accepts exactly the looks render accepts (a missing painting, a bad
    // regions spec, a palette the map cannot be made from).
    if (!opt->print_default) {
      build_map(look);
      Look base = look;
      base.parts.clear();
      // And its stroke textures (an image must be readable).
      const auto check_texture = [&](const Look& l, const std::string& where) {
        if (l.strokes.texture.empty() || is_builtin_stroke_texture(l.strokes.texture)) return;
        try {
          load_stroke_texture(l.strokes.texture);
        } catch (const Error& e) {
          throw Error(opt->check, where + "lines.texture: " + e.what());
        }
      };
      check_texture(look, "");
      for (std::size_t r = 0; r < look.parts.size(); ++r) {
        const std::string where = "parts[" + std::to_string(r) + "]";
        const Look ruled = apply_rule(base, look.parts[r], look_name(look), where);
        if (!look.parts[r].shading.is_null()) build_map(ruled);
        check_texture(ruled, where + ".");
      }
    }
    if (!opt->out.empty()) {
      save_look(look, opt->out);
      std::cerr << "airbrush: wrote " << opt->out << "\n";
      return;
    }
    std::cout << look_text(look);
  });
}

}  // namespace airbrush::cli
