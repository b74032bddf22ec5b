# Unit tests of common/study.
upwash_add_test(upwash_study_tests
  SOURCES test_cost_table.cpp test_ekf_tuning.cpp test_montecarlo.cpp test_noise_covariances.cpp test_robustness.cpp
  LIBS upwash::study)
target_compile_definitions(upwash_study_tests PRIVATE UPWASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")
# Full-resolution tables and full wake-model runs: label `slow` so the sanitizer pass can skip them
# (and not build them: UPWASH_BUILD_SLOW_TESTS=OFF).
if(UPWASH_BUILD_SLOW_TESTS)
  upwash_add_test(upwash_study_slow_tests SOURCES test_study_cost_model.cpp LIBS upwash::study LABELS slow)
endif()
