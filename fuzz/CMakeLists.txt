# libFuzzer targets (configure with -DAIRBRUSH_FUZZ=ON and clang; fuzz/run.sh does it all). Each target does
# one thing fast, so that a campaign reaches millions of inputs: parsing apart from what a mesh becomes,
# decoding apart from finding a disk.

set(AIRBRUSH_FUZZ_TARGETS fuzz_mesh fuzz_mesh_lines fuzz_image fuzz_lit_sphere fuzz_json_formats
  fuzz_json_depth fuzz_jobs fuzz_cli_parsers)
foreach(t ${AIRBRUSH_FUZZ_TARGETS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE airbrush_core)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_json_depth PRIVATE airbrush_cli_options)
target_link_libraries(fuzz_jobs PRIVATE airbrush_cli_options)
target_link_libraries(fuzz_cli_parsers PRIVATE airbrush_cli_options)
