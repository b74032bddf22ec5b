# Unit tests of common/sim.
upwash_add_test(upwash_sim_tests
  SOURCES test_formation_sim.cpp test_formation_optimum.cpp test_metrics.cpp test_optimum.cpp test_run_folder.cpp test_run_tally.cpp
  LIBS upwash::sim)
target_compile_definitions(upwash_sim_tests PRIVATE UPWASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")
