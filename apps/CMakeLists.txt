add_subdirectory(cli)
if(AIRBRUSH_BUILD_STUDIO)
  add_subdirectory(studio)
endif()
