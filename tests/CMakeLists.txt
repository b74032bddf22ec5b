# Unit tests mirror common/; integration tests start real processes; install tests run the installed
# programs; bench holds the benchmarks. tools: test-only programs the integration tests run,
# built where the multi-host integration tests are (a DDS build), before integration/ so that it
# can ask for their targets.
add_subdirectory(unit)
if(UPWASH_BUILD_DDS)
  add_subdirectory(tools)
endif()
add_subdirectory(integration)
add_subdirectory(install)
if(UPWASH_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(UPWASH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
