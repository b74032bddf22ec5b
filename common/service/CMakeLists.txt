# common/service: what every DDS service process shares (flags and exit codes, signals,
# readiness, Progress, RunControl, lost peers, invalid-data counts, participant names and the
# process table, the mapping between the components' types and the wire).
upwash_add_library(service
  src/cli.cpp src/identity.cpp src/invalid_data.cpp src/journal.cpp src/names.cpp src/progress.cpp src/runtime.cpp src/shutdown.cpp
  src/wire_adapter.cpp)
target_link_libraries(upwash_service PUBLIC upwash::dds upwash::config CLI11::CLI11 Threads::Threads)
target_link_libraries(upwash_service PRIVATE upwash::program)  # --version
