# The core: everything without OpenGL, one static library per module, each linking only the modules below it
# (so the layering is enforced by the build: a module that includes one it may not use fails to link):
#   core (errors, files, JSON, parallel passes)
#   geometry -> core          image -> core
#   lines -> geometry         shading -> image
#   look -> lines, shading, image
# Each is also airbrush::<module>; airbrush_core is all six, for the apps and tests that use the whole core.
# airbrush_check_uses(NAME modules...): the files of src/airbrush/NAME may include only its own headers and
# those of the modules listed (all of them, not only the direct ones); any other airbrush include stops the
# configure step, naming the file and the include. A module's internal/ headers are its own: no other
# module, app or binding may include them (airbrush_check_public_includes).
function(airbrush_check_uses name)
  file(GLOB files CONFIGURE_DEPENDS airbrush/${name}/*.cpp airbrush/${name}/*.h airbrush/${name}/internal/*.h)
  foreach(file ${files})
    file(STRINGS ${file} includes REGEX "^#include \"airbrush/[a-z_]+/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"airbrush/([a-z_]+)/.*" "\\1" used "${line}")
      if(NOT used STREQUAL name AND NOT used IN_LIST ARGN)
        message(FATAL_ERROR "${file}: ${line}: module '${name}' may not use '${used}' (it uses: ${ARGN})")
      endif()
      if(NOT used STREQUAL name AND line MATCHES "/internal/")
        message(FATAL_ERROR "${file}: ${line}: another module's internal header")
      endif()
    endforeach()
  endforeach()
endfunction()

# airbrush_check_public_includes(DIR [NO_GL]): the sources under DIR (an app, the Python bindings) use the
# library through its public headers only (none of src/airbrush/*/internal/), reach into no other folder of
# the project ("../"), and with NO_GL include no OpenGL, EGL or GLFW header (they render through
# PortraitRenderer). Any other include stops the configure step, naming the file and the include.
function(airbrush_check_public_includes dir)
  cmake_parse_arguments(ARG "NO_GL" "" "" ${ARGN})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS ${dir}/*.cpp ${dir}/*.h)
  foreach(file ${files})
    file(STRINGS ${file} includes REGEX "^#include ")
    foreach(line ${includes})
      if(line MATCHES "^#include \"airbrush/[a-z_]+/internal/")
        message(FATAL_ERROR "${file}: ${line}: an internal header of the library (use its public headers)")
      elseif(line MATCHES "^#include \"\\.\\./")
        message(FATAL_ERROR "${file}: ${line}: reaches into another folder of the project")
      elseif(ARG_NO_GL AND line MATCHES "^#include <(epoxy|GL|GLFW|EGL)/")
        message(FATAL_ERROR "${file}: ${line}: no OpenGL here (render through airbrush/render/portrait.h)")
      endif()
    endforeach()
  endforeach()
endfunction()

# airbrush_module(NAME USES modules... PUBLIC libs... PRIVATE libs...): the library of src/airbrush/NAME,
# checked by airbrush_check_uses.
function(airbrush_module name)
  cmake_parse_arguments(ARG "" "" "USES;PUBLIC;PRIVATE" ${ARGN})
  airbrush_check_uses(${name} ${ARG_USES})
  file(GLOB sources CONFIGURE_DEPENDS airbrush/${name}/*.cpp)
  add_library(airbrush_module_${name} STATIC ${sources})
  add_library(airbrush::${name} ALIAS airbrush_module_${name})
  target_include_directories(airbrush_module_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(airbrush_module_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
endfunction()
airbrush_module(core PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json)
airbrush_module(geometry USES core
  PUBLIC airbrush::core PRIVATE assimp::assimp tinyobjloader::tinyobjloader ZLIB::ZLIB meshoptimizer::meshoptimizer)
airbrush_module(lines USES core geometry PUBLIC airbrush::geometry)
airbrush_module(image USES core PUBLIC airbrush::core PRIVATE OpenEXR::OpenEXR PkgConfig::STB ZLIB::ZLIB)
airbrush_module(shading USES core image PUBLIC airbrush::image)
airbrush_module(look USES core geometry lines image shading PUBLIC airbrush::lines airbrush::shading)
add_library(airbrush_core INTERFACE)
target_link_libraries(airbrush_core INTERFACE airbrush::look)

if(AIRBRUSH_FUZZ)
  return()
endif()

# airbrush_vector: strokes as layered SVG and PDF (cairo), for illustrators and pen plotters. No OpenGL.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)
file(GLOB AIRBRUSH_VECTOR_SOURCES CONFIGURE_DEPENDS airbrush/vector/*.cpp)
airbrush_check_uses(vector core geometry lines image shading look)
add_library(airbrush_vector STATIC ${AIRBRUSH_VECTOR_SOURCES})
target_link_libraries(airbrush_vector PUBLIC airbrush::look PRIVATE PkgConfig::CAIRO)

# airbrush_video: frames as one video (libavcodec, libavformat, libswscale: Debian's FFmpeg). No OpenGL.
# The libraries are opened when a video is first written (video/internal/libav.h says why): their headers
# only at build time, and libdl.
pkg_check_modules(LIBAV REQUIRED libavcodec libavformat libavutil libswscale)
file(GLOB AIRBRUSH_VIDEO_SOURCES CONFIGURE_DEPENDS airbrush/video/*.cpp)
airbrush_check_uses(video core image)
add_library(airbrush_video STATIC ${AIRBRUSH_VIDEO_SOURCES})
target_include_directories(airbrush_video PRIVATE ${LIBAV_INCLUDE_DIRS})
target_link_libraries(airbrush_video PUBLIC airbrush::image PRIVATE ${CMAKE_DL_LIBS})

# airbrush_render: the OpenGL renderer (EGL headless or a window's context).
# Shaders are .glsl files here, embedded into generated headers at build time.
file(GLOB AIRBRUSH_RENDER_SOURCES CONFIGURE_DEPENDS airbrush/render/*.cpp)
file(GLOB AIRBRUSH_SHADERS CONFIGURE_DEPENDS airbrush/render/shaders/*.glsl)
set(AIRBRUSH_SHADER_HEADERS)
foreach(shader ${AIRBRUSH_SHADERS})
  get_filename_component(stem ${shader} NAME_WE)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/generated/airbrush/shaders/${stem}_glsl.h)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${shader} -DOUTPUT=${header} -DNAME=k_${stem}_glsl
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${shader} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding shader ${stem}.glsl")
  list(APPEND AIRBRUSH_SHADER_HEADERS ${header})
endforeach()
airbrush_check_uses(render core geometry lines image shading look vector shaders)
add_library(airbrush_render STATIC ${AIRBRUSH_RENDER_SOURCES} ${AIRBRUSH_SHADER_HEADERS})
target_include_directories(airbrush_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(airbrush_render PUBLIC airbrush_core airbrush_vector PkgConfig::EPOXY)
