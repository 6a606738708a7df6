// airbrush: the command-line tool. Each subcommand lives in its own file (cmd_*.cpp).
#include <iostream>

#include "airbrush/core/error.h"
#include "cli_common.h"

int main(int argc, char** argv) {
  CLI::App app{
      "airbrush: air-brushed portrait rendering of 3-D meshes (lit-sphere shading, soft warm/cool lines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "airbrush " AIRBRUSH_VERSION);
  airbrush::cli::add_info_command(app);
  airbrush::cli::add_lines_command(app);
  airbrush::cli::add_envmap_command(app);
  airbrush::cli::add_look_command(app);
  airbrush::cli::add_render_command(app);
  airbrush::cli::add_batch_command(app);
  airbrush::cli::require_finite_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A first word that is no command: name it and the commands there are, rather than CLI11's "A subcommand
    // is required" (or "The following arguments were not expected").
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) {
      std::string commands;
      for (const CLI::App* sub : app.get_subcommands({}))
        commands += (commands.empty() ? "" : ", ") + sub->get_name();
      std::cerr << "airbrush: " << airbrush::printable_line(argv[1]) << ": no such command (the commands are "
                << commands << "; see --help)" << std::endl;
      return 2;
    }
    // One line, like every other error: CLI11's message names the option.
    std::cerr << "airbrush: " << airbrush::printable_line(e.what()) << " (see --help)" << std::endl;
    return 2;
  } catch (const airbrush::cli::ReportedFailure& f) {
    return f.code;
  } catch (const airbrush::Error& e) {
    std::cerr << "airbrush: " << airbrush::printable_line(e.message_as_options()) << std::endl;
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::cerr << "airbrush: out of memory" << std::endl;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "airbrush: internal error: " << airbrush::printable_line(e.what()) << std::endl;
    return 1;
  }
  return 0;
}
