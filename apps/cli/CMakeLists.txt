# The option tables and their parsers (no rendering): the CLI's, and the fuzz targets' that drive them.
set(AIRBRUSH_CLI_OPTION_SOURCES job_options.cpp render_options.cpp mesh_options.cpp view_options.cpp
  cli_common.cpp cli_parse.cpp sequence_options.cpp)
add_library(airbrush_cli_options STATIC ${AIRBRUSH_CLI_OPTION_SOURCES})
target_include_directories(airbrush_cli_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airbrush_cli_options PUBLIC airbrush_core CLI11::CLI11)
airbrush_precompile_headers(airbrush_cli_options <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector>)
if(AIRBRUSH_FUZZ)
  return()
endif()

file(GLOB AIRBRUSH_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
list(TRANSFORM AIRBRUSH_CLI_OPTION_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM AIRBRUSH_CLI_SOURCES ${AIRBRUSH_CLI_OPTION_SOURCES})
add_executable(airbrush ${AIRBRUSH_CLI_SOURCES})
target_link_libraries(airbrush PRIVATE airbrush_cli_options airbrush_render airbrush_vector airbrush_video)
airbrush_precompile_headers(airbrush <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector>)
target_compile_definitions(airbrush PRIVATE AIRBRUSH_VERSION="${PROJECT_VERSION}")  # --version
install(TARGETS airbrush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
