# common/study: many runs of common/sim: cost tables and the study context, EKF tuning with the
# optimisers, Monte Carlo, their statistics and the tuned-file format, on a parallel loop.
upwash_add_library(study
  src/cost_table.cpp src/study_context.cpp src/study_statistics.cpp src/noise_covariances.cpp
  src/ekf_tuning.cpp src/montecarlo.cpp src/robustness.cpp)
target_link_libraries(upwash_study PUBLIC upwash::sim upwash::optim PRIVATE yaml-cpp Threads::Threads)
