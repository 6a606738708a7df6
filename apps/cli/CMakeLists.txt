file(GLOB AIRBRUSH_CLI_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(airbrush ${AIRBRUSH_CLI_SOURCES})
target_link_libraries(airbrush PRIVATE airbrush_core airbrush_render airbrush_vector CLI11::CLI11)
target_compile_definitions(airbrush PRIVATE AIRBRUSH_VERSION="${PROJECT_VERSION}")  # --version
install(TARGETS airbrush RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
