# airbrush_core: everything without OpenGL (geometry, lines, image, shading, look).
file(GLOB AIRBRUSH_CORE_SOURCES CONFIGURE_DEPENDS
  airbrush/core/*.cpp airbrush/geometry/*.cpp airbrush/lines/*.cpp
  airbrush/image/*.cpp airbrush/shading/*.cpp airbrush/look/*.cpp)
add_library(airbrush_core STATIC ${AIRBRUSH_CORE_SOURCES})
target_include_directories(airbrush_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(airbrush_core
  PUBLIC glm::glm TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE assimp::assimp tinyobjloader::tinyobjloader ZLIB::ZLIB OpenEXR::OpenEXR PkgConfig::STB)

# airbrush_render: the OpenGL renderer (EGL headless or a window's context).
file(GLOB AIRBRUSH_RENDER_SOURCES CONFIGURE_DEPENDS airbrush/render/*.cpp)
if(AIRBRUSH_RENDER_SOURCES)
  add_library(airbrush_render STATIC ${AIRBRUSH_RENDER_SOURCES})
  target_link_libraries(airbrush_render PUBLIC airbrush_core PkgConfig::EPOXY PkgConfig::EGL)
endif()
