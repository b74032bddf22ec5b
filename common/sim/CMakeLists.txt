# common/sim: one formation run in this process (the same components the services run, no DDS):
# the factory, the run loop, its records, run folder, metrics, optimum and run tally.
add_library(upwash_sim STATIC src/factory.cpp src/formation_sim.cpp src/metrics.cpp src/optimum.cpp src/run_folder.cpp
            src/run_tally.cpp)
add_library(upwash::sim ALIAS upwash_sim)
target_include_directories(upwash_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_sim PUBLIC upwash::config upwash::aero upwash::esc upwash::flight
                                 PRIVATE nlohmann_json::nlohmann_json)
upwash_target_defaults(upwash_sim)
