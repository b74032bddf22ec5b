# common/study: many runs of common/sim: cost tables and the study context, EKF tuning with the
# optimisers, Monte Carlo, their statistics and the tuned-file format, on a parallel loop.
add_library(upwash_study STATIC src/cost_table.cpp src/study_context.cpp src/study_statistics.cpp src/noise_covariances.cpp
            src/ekf_tuning.cpp src/montecarlo.cpp)
add_library(upwash::study ALIAS upwash_study)
target_include_directories(upwash_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_study PUBLIC upwash::sim upwash::optim PRIVATE yaml-cpp Threads::Threads)
upwash_target_defaults(upwash_study)
