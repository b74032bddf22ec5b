# common/sim: one formation run in this process (the same components the services run, no DDS):
# the factory, the run loop, its records, run folder, metrics, optimum and run tally.
upwash_add_library(sim
  src/factory.cpp src/formation_optimum.cpp src/formation_sim.cpp src/metrics.cpp src/optimum.cpp src/run_folder.cpp
  src/run_tally.cpp)
target_link_libraries(upwash_sim PUBLIC upwash::config upwash::aero upwash::esc upwash::flight
                                 PRIVATE nlohmann_json::nlohmann_json)
