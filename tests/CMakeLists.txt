find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB AIRBRUSH_CORE_TESTS CONFIGURE_DEPENDS geometry/*.cpp lines/*.cpp image/*.cpp shading/*.cpp look/*.cpp)
add_executable(airbrush_core_tests ${AIRBRUSH_CORE_TESTS} test_support.cpp)
target_link_libraries(airbrush_core_tests PRIVATE airbrush_core GTest::gtest_main)
target_compile_definitions(airbrush_core_tests PRIVATE
  AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  AIRBRUSH_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
  AIRBRUSH_CLI="$<TARGET_FILE:airbrush>")
add_dependencies(airbrush_core_tests airbrush)
gtest_discover_tests(airbrush_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The renderer's tests: headless (EGL), no DISPLAY anywhere.
file(GLOB AIRBRUSH_RENDER_TESTS CONFIGURE_DEPENDS render/*.cpp)
add_executable(airbrush_render_tests ${AIRBRUSH_RENDER_TESTS} test_support.cpp)
target_link_libraries(airbrush_render_tests PRIVATE airbrush_render GTest::gtest_main)
target_compile_definitions(airbrush_render_tests PRIVATE
  AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
  AIRBRUSH_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
  AIRBRUSH_CLI="$<TARGET_FILE:airbrush>")
add_dependencies(airbrush_render_tests airbrush)
gtest_discover_tests(airbrush_render_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 600 ENVIRONMENT "DISPLAY=;WAYLAND_DISPLAY=")

# The studio: its document and undo history (no GL), and whole sessions in a real window under Xvfb.
if(AIRBRUSH_BUILD_STUDIO)
  add_executable(airbrush_studio_tests studio/document_test.cpp studio/session_test.cpp test_support.cpp)
  target_link_libraries(airbrush_studio_tests PRIVATE airbrush_studio_doc airbrush_core GTest::gtest_main)
  target_compile_definitions(airbrush_studio_tests PRIVATE
    AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
    AIRBRUSH_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
    AIRBRUSH_CLI="$<TARGET_FILE:airbrush>"
    AIRBRUSH_STUDIO="$<TARGET_FILE:airbrush-studio>")
  add_dependencies(airbrush_studio_tests airbrush airbrush-studio)
  gtest_discover_tests(airbrush_studio_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
