// airbrush-studio [MESH] [--look LOOK.json] [--screenshot FILE] [--script FILE]
#include <CLI/CLI.hpp>

#include <iostream>

#include "airbrush/core/error.h"
#include "studio_app.h"

int main(int argc, char** argv) {
  CLI::App app{"airbrush-studio: build a look on a real mesh from a real painting, live"};
  airbrush::studio::StudioOptions options;
  app.add_option("mesh", options.mesh, "Mesh file or builtin:NAME")->capture_default_str();
  app.add_option("--look", options.look, "A look to open (JSON)");
  app.add_option("--screenshot", options.screenshot,
                 "Render the first frames, save the window here (PNG), and exit");
  app.add_option("--script", options.script,
                 "Run a scripted session (see apps/studio/script.cpp), then exit");
  app.add_option("--recovery", options.recovery, "The autosave file")->capture_default_str();
  app.add_option("--width", options.width, "Window width")->check(CLI::Range(640, 8192));
  app.add_option("--height", options.height, "Window height")->check(CLI::Range(480, 8192));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as the CLI's are.
    std::cerr << "airbrush-studio: " << airbrush::printable_line(e.what()) << " (see --help)" << std::endl;
    return 2;
  }
  try {
    airbrush::studio::check_inputs(options);  // before a window: bad input is an error without a display too
    airbrush::studio::StudioApp studio(options);
    return studio.run();
  } catch (const airbrush::Error& e) {
    std::cerr << "airbrush-studio: " << airbrush::printable_line(e.what()) << std::endl;
    return e.exit_code();
  } catch (const std::exception& e) {
    std::cerr << "airbrush-studio: internal error: " << airbrush::printable_line(e.what()) << std::endl;
    return 1;
  }
}
