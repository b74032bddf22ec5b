# Libraries, no main(). Order follows dependencies.
add_subdirectory(params)
add_subdirectory(aero)
add_subdirectory(esc)
add_subdirectory(flight)
add_subdirectory(config)
add_subdirectory(sim)
add_subdirectory(optim)
add_subdirectory(study)
if(UPWASH_BUILD_DDS)
  add_subdirectory(dds)
  add_subdirectory(service)
endif()
add_subdirectory(program)  # last: its --version records the DDS vendor's version found above
