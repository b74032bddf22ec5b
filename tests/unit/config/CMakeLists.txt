upwash_add_test(config_scenario_test SOURCES scenario_test.cpp LIBS upwash::config)
target_compile_definitions(config_scenario_test PRIVATE UPWASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/deploy/scenarios")
upwash_add_test(upwash_config_parameters_test SOURCES test_parameters.cpp LIBS upwash::config)
target_compile_definitions(upwash_config_parameters_test PRIVATE UPWASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
