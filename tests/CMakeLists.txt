# Unit tests mirror common/; integration tests start real processes; install tests run the installed
# programs; bench holds the benchmarks.
add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(install)
if(UPWASH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(UPWASH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
