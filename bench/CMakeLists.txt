# Google Benchmark programs. Each reports its figures against a floor measured in the same run.
file(GLOB AIRBRUSH_CORE_BENCH CONFIGURE_DEPENDS core_*.cpp)
foreach(src ${AIRBRUSH_CORE_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE airbrush_core benchmark::benchmark ZLIB::ZLIB)
  target_compile_definitions(bench_${name} PRIVATE AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data")
endforeach()

# Renderer benchmarks: headless EGL; each figure against a bare render pass measured in the same run.
file(GLOB AIRBRUSH_RENDER_BENCH CONFIGURE_DEPENDS render_*.cpp)
foreach(src ${AIRBRUSH_RENDER_BENCH})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_link_libraries(bench_${name} PRIVATE airbrush_render airbrush_video benchmark::benchmark)
  target_compile_definitions(bench_${name} PRIVATE AIRBRUSH_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
    AIRBRUSH_CLI="$<TARGET_FILE:airbrush>")
endforeach()
