find_package(GTest REQUIRED)
include(GoogleTest)

# airbrush_add_test_suite(NAME SOURCES... LIBS ... TIMEOUT s [LABEL l]): a GoogleTest binary that knows where the
# shared data, its output folder and the CLI are, registered with CTest test by test.
function(airbrush_add_test_suite name)
  cmake_parse_arguments(ARG "" "TIMEOUT;LABEL" "SOURCES;LIBS;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES} test_support.cpp part_meshes.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  airbrush_precompile_headers(${name} <gtest/gtest.h> <nlohmann/json.hpp> <string> <vector>)
  target_compile_definitions(${name} PRIVATE
    AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
    AIRBRUSH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    AIRBRUSH_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
    AIRBRUSH_CLI="$<TARGET_FILE:airbrush>")
  add_dependencies(${name} airbrush ${ARG_DEPENDS})
  set(label ${ARG_LABEL})
  if(NOT label)
    set(label core)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS ${label})
endfunction()

# Each module's tests sit in its own folder; the CLI's, as a user runs it, in cli/ (cli/gl/ for the commands
# that render, which run with the renderer's tests).
file(GLOB AIRBRUSH_CORE_TESTS CONFIGURE_DEPENDS core/*.cpp geometry/*.cpp lines/*.cpp image/*.cpp shading/*.cpp look/*.cpp
  cli/*.cpp)
airbrush_add_test_suite(airbrush_core_tests SOURCES ${AIRBRUSH_CORE_TESTS} LIBS airbrush_core TIMEOUT 300)
# libpng and zlib read back what the PNG encoder writes (tests/image/png_encoder_test.cpp).
target_link_libraries(airbrush_core_tests PRIVATE PNG::PNG ZLIB::ZLIB)

# The vector exporters' own tests (no GL).
file(GLOB AIRBRUSH_VECTOR_TESTS CONFIGURE_DEPENDS vector/*.cpp)
airbrush_add_test_suite(airbrush_vector_tests SOURCES ${AIRBRUSH_VECTOR_TESTS} LIBS airbrush_vector TIMEOUT 300)

# The renderer's tests: headless (EGL), labelled gl. scripts/test runs every test with DISPLAY unset, and
# under ASan runs the gl ones with leak checking off: Mesa's llvmpipe leaves allocations from its JIT-compiled
# code at exit, which LSan cannot attribute to a library to suppress. Address and UB checks stay on.
file(GLOB AIRBRUSH_RENDER_TESTS CONFIGURE_DEPENDS render/*.cpp cli/gl/*.cpp)
airbrush_add_test_suite(airbrush_render_tests SOURCES ${AIRBRUSH_RENDER_TESTS} LIBS airbrush_render airbrush_vector
  airbrush_video TIMEOUT 600 LABEL gl)
# It checks what the public render headers include, alone: a unity build would let its neighbours' in.
set_source_files_properties(render/public_headers_test.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# The studio: its document and undo history (no GL), and whole sessions in a real window under Xvfb.
if(AIRBRUSH_BUILD_STUDIO)
  airbrush_add_test_suite(airbrush_studio_tests SOURCES studio/document_test.cpp studio/session_test.cpp
    LIBS airbrush_studio_doc airbrush_core TIMEOUT 600 DEPENDS airbrush-studio LABEL gl)
  target_compile_definitions(airbrush_studio_tests PRIVATE AIRBRUSH_STUDIO="$<TARGET_FILE:airbrush-studio>")
endif()

# The render-farm recipe on a real single-node Slurm cluster that the test starts and stops itself (label
# farm; it uses the Release CLI, so the sanitizer pass leaves it out).
add_test(NAME farm.slurm_array
  COMMAND ${CMAKE_SOURCE_DIR}/tests/farm/slurm_farm_test.sh $<TARGET_FILE:airbrush> ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/test-output/slurm ${CMAKE_BINARY_DIR})
set_tests_properties(farm.slurm_array PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 400)

# cmake --install into a fresh prefix, and the programs and the Python package used from there (labels gl and
# python; it installs the Release build, so the sanitizer pass leaves it out with them).
if(AIRBRUSH_BUILD_PYTHON)
  add_test(NAME install.prefix
    COMMAND ${CMAKE_SOURCE_DIR}/tests/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/install)
  set_tests_properties(install.prefix PROPERTIES LABELS "gl;python" TIMEOUT 120 RESOURCE_LOCK build_folder)
  # Every shell block of the README and docs/*.md, as printed, in a folder that looks like a fresh clone
  # (tests/docs/run_doc_commands.py says how blocks are marked; it installs and pip-installs this build).
  add_test(NAME docs.shell_blocks
    COMMAND ${AIRBRUSH_PYTHON} ${CMAKE_SOURCE_DIR}/tests/docs/run_doc_commands.py ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/docs ${CMAKE_SOURCE_DIR}/../shared/data)
  set_tests_properties(docs.shell_blocks PROPERTIES LABELS "gl;python" TIMEOUT 600 RESOURCE_LOCK build_folder)
endif()

# The Python module's tests (pytest), on the package pip installs into a fresh virtual environment
# (python.pip_install, reusing this build folder) and the CLI installed with it, run from outside the source
# tree (labels gl and python: they render through EGL).
if(AIRBRUSH_BUILD_PYTHON)
  set(AIRBRUSH_TEST_VENV ${CMAKE_BINARY_DIR}/test-output/python-venv)
  add_test(NAME python.pip_install
    COMMAND ${CMAKE_SOURCE_DIR}/tests/install/pip_install_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
            ${AIRBRUSH_TEST_VENV} ${AIRBRUSH_PYTHON})
  set_tests_properties(python.pip_install PROPERTIES LABELS "gl;python" TIMEOUT 300 FIXTURES_SETUP python_venv
    RESOURCE_LOCK build_folder)
  add_test(NAME python.pytest
    COMMAND ${AIRBRUSH_TEST_VENV}/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${AIRBRUSH_TEST_VENV})
  set_tests_properties(python.pytest PROPERTIES LABELS "gl;python" TIMEOUT 600 FIXTURES_REQUIRED python_venv
    ENVIRONMENT "AIRBRUSH_CLI=${AIRBRUSH_TEST_VENV}/bin/airbrush;AIRBRUSH_EXPECTED_PACKAGE_DIR=${AIRBRUSH_TEST_VENV};AIRBRUSH_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/data;AIRBRUSH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output;AIRBRUSH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
