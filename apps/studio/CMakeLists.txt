# airbrush-studio: GLFW + Dear ImGui over the same renderer. The document, its session (undo, autosave,
# recent files) are GL-free (airbrush_studio_doc) so the tests can use them without a window.
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(airbrush_studio_doc STATIC document.cpp document_session.cpp)
target_include_directories(airbrush_studio_doc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airbrush_studio_doc PUBLIC airbrush_core)
add_executable(airbrush-studio main.cpp studio_app.cpp studio_menus.cpp studio_parts.cpp window.cpp viewport.cpp
  panels.cpp parts_panel.cpp capture_editor.cpp dialogs.cpp map_preview.cpp painting.cpp preview_texture.cpp
  script.cpp recording.cpp)
target_link_libraries(airbrush-studio PRIVATE airbrush_studio_doc airbrush_render airbrush_vector airbrush_video PkgConfig::IMGUI glfw CLI11::CLI11 ${CMAKE_DL_LIBS})
airbrush_precompile_headers(airbrush-studio <imgui.h> <nlohmann/json.hpp> <string> <vector>)
install(TARGETS airbrush-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
