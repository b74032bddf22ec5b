# common/sim: the in-process formation simulation (the same components the services run, no DDS).
add_library(upwash_sim STATIC src/cost_table.cpp src/factory.cpp src/formation_sim.cpp src/metrics.cpp src/optimum.cpp src/run_folder.cpp src/run_tally.cpp
            src/study_context.cpp src/study_statistics.cpp src/noise_covariances.cpp src/ekf_tuning.cpp src/montecarlo.cpp)
add_library(upwash::sim ALIAS upwash_sim)
target_include_directories(upwash_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_sim PUBLIC upwash::config upwash::aero upwash::esc upwash::flight upwash::optim
                                 PRIVATE nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
upwash_target_defaults(upwash_sim)
