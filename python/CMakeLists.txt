# The Python module: airbrush/ (a package) in build/python, importable with PYTHONPATH=build/python.
# Built with Debian's python3 (/usr/bin/python3, with python3-pybind11 and python3-numpy) when present, so a
# pyenv or virtualenv python on the PATH does not change what the module is built for.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)

set(AIRBRUSH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/airbrush)
# NO_EXTRAS: no link-time optimisation (a serial LTO link of the whole renderer costs minutes of CI for no
# measurable gain: the work is in the static libraries, compiled as usual).
file(GLOB AIRBRUSH_PYTHON_SOURCES CONFIGURE_DEPENDS src/*.cpp)
pybind11_add_module(airbrush_python MODULE NO_EXTRAS ${AIRBRUSH_PYTHON_SOURCES})
set_target_properties(airbrush_python PROPERTIES OUTPUT_NAME _native LIBRARY_OUTPUT_DIRECTORY ${AIRBRUSH_PYTHON_DIR})
target_link_libraries(airbrush_python PRIVATE airbrush_render)
# Not pybind11/stl.h: a file that includes it converts STL types by value, which not every file wants.
airbrush_precompile_headers(airbrush_python <pybind11/pybind11.h> <pybind11/numpy.h> <nlohmann/json.hpp> <string>)
target_compile_definitions(airbrush_python PRIVATE AIRBRUSH_VERSION="${PROJECT_VERSION}")
set(AIRBRUSH_PYTHON_FILES __init__.py _cli.py _live_fields.py _one_line_errors.py __init__.pyi envmap.pyi py.typed)
foreach(file ${AIRBRUSH_PYTHON_FILES})
  configure_file(airbrush/${file} ${AIRBRUSH_PYTHON_DIR}/${file} COPYONLY)
endforeach()
set(AIRBRUSH_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
  CACHE STRING "Where cmake --install puts the Python package, under the prefix")
install(TARGETS airbrush_python LIBRARY DESTINATION ${AIRBRUSH_PYTHON_INSTALL_DIR}/airbrush)
list(TRANSFORM AIRBRUSH_PYTHON_FILES PREPEND airbrush/)
install(FILES ${AIRBRUSH_PYTHON_FILES} DESTINATION ${AIRBRUSH_PYTHON_INSTALL_DIR}/airbrush)
# For the tests (tests/CMakeLists.txt runs pytest with this interpreter).
set(AIRBRUSH_PYTHON ${Python_EXECUTABLE} CACHE INTERNAL "The python the module is built for")
