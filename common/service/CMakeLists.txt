# common/service: what every DDS service process shares (flags and exit codes, signals,
# readiness, Progress, RunControl, lost peers, invalid-data counts, participant names and the
# process table, the mapping between the components' types and the wire).
add_library(upwash_service STATIC
  src/cli.cpp
  src/invalid_data.cpp
  src/names.cpp
  src/progress.cpp
  src/runtime.cpp
  src/shutdown.cpp
  src/wire_adapter.cpp)
add_library(upwash::service ALIAS upwash_service)
target_include_directories(upwash_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_service PUBLIC upwash::dds upwash::config CLI11::CLI11 Threads::Threads)
upwash_target_defaults(upwash_service)
target_link_libraries(upwash_service PRIVATE upwash::program)  # --version
