# Unit tests of common/config: scenario files, and the parameter key lists docs/PARAMETERS.md shows.
upwash_add_test(upwash_config_tests SOURCES test_scenario.cpp test_parameters.cpp LIBS upwash::config)
target_compile_definitions(upwash_config_tests PRIVATE UPWASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios"
                                                       UPWASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
