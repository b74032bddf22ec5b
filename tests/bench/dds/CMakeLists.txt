# tests/bench/dds: upwash-dds-bench, the DDS performance benchmark (not a timed test), and its
# helper upwash-dds-bench-peer (echo server, follower clients). Run it with run-dds-bench.
if(UPWASH_BUILD_DDS)
  add_library(upwash_dds_bench_support STATIC timing.cpp process.cpp)
  target_include_directories(upwash_dds_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(upwash_dds_bench_support PUBLIC cxx_std_20)
  upwash_target_defaults(upwash_dds_bench_support)

  add_executable(upwash-dds-bench-peer peer.cpp)
  target_link_libraries(upwash-dds-bench-peer PRIVATE upwash_dds_bench_support upwash::dds upwash::sim upwash::config upwash::service
                                                      upwash::aero CLI11::CLI11 nlohmann_json::nlohmann_json
                                                      Threads::Threads)
  upwash_target_defaults(upwash-dds-bench-peer)

  add_executable(upwash-dds-bench bench.cpp)
  target_link_libraries(upwash-dds-bench PRIVATE upwash_dds_bench_support upwash::service upwash::launch_profile
                                                 CLI11::CLI11 nlohmann_json::nlohmann_json)
  add_dependencies(upwash-dds-bench upwash-launch-siblings)  # it starts the programs beside upwash-launch
  target_compile_definitions(upwash-dds-bench PRIVATE
    UPWASH_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UPWASH_BENCH_BUILD_DIR="${PROJECT_BINARY_DIR}"
    UPWASH_BENCH_PEER="$<TARGET_FILE:upwash-dds-bench-peer>")
  upwash_target_defaults(upwash-dds-bench)
  # Building the bench builds what it starts, where those targets exist in this tree.
  add_dependencies(upwash-dds-bench upwash-dds-bench-peer)
  foreach(service upwash-wake upwash-uav upwash-esc upwash-clock upwash-recorder)
    if(TARGET ${service})
      add_dependencies(upwash-dds-bench ${service})
    endif()
  endforeach()
endif()
