# airbrush_core: everything without OpenGL (geometry, lines, image, shading, look).
file(GLOB AIRBRUSH_CORE_SOURCES CONFIGURE_DEPENDS
  airbrush/core/*.cpp airbrush/geometry/*.cpp airbrush/lines/*.cpp
  airbrush/image/*.cpp airbrush/shading/*.cpp airbrush/look/*.cpp)
add_library(airbrush_core STATIC ${AIRBRUSH_CORE_SOURCES})
target_include_directories(airbrush_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airbrush_core
  PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp tinyobjloader::tinyobjloader ZLIB::ZLIB OpenEXR::OpenEXR PNG::PNG PkgConfig::STB)

if(AIRBRUSH_FUZZ)
  return()
endif()

# airbrush_vector: strokes as layered SVG and PDF (cairo), for illustrators and pen plotters. No OpenGL.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)
file(GLOB AIRBRUSH_VECTOR_SOURCES CONFIGURE_DEPENDS airbrush/vector/*.cpp)
add_library(airbrush_vector STATIC ${AIRBRUSH_VECTOR_SOURCES})
target_link_libraries(airbrush_vector PUBLIC airbrush_core PRIVATE PkgConfig::CAIRO)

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
add_library(airbrush_render STATIC ${AIRBRUSH_RENDER_SOURCES} ${AIRBRUSH_SHADER_HEADERS})
target_include_directories(airbrush_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(airbrush_render PUBLIC airbrush_core airbrush_vector PkgConfig::EPOXY)
