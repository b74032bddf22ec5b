# tests/unit/launch: services/launch's parts that are units (which DDS profile a run gets, the
# deployment file).
upwash_add_test(upwash_launch_tests SOURCES test_deployment.cpp test_profile.cpp LIBS upwash::launch_profile upwash::config)
get_filename_component(_upwash_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
target_compile_definitions(upwash_launch_tests PRIVATE UPWASH_SOURCE_DIR="${_upwash_root}")
