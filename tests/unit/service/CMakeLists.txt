# tests/unit/service: common/service, and the service executables as processes.
#
# upwash_service_tests open no DDS participant. upwash_service_dds_tests do, and start the
# services, so they run through tests/netns-run (a private network namespace with only lo: no
# DDS packet leaves the machine) with the ctest label "dds", like tests/unit/dds.
get_filename_component(_upwash_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)

upwash_add_test(upwash_service_tests
  SOURCES test_cli.cpp test_identity.cpp test_invalid_data.cpp test_names.cpp test_wire_adapter.cpp
  LIBS upwash::service)

add_executable(upwash_service_dds_tests test_processes.cpp test_progress.cpp test_runtime.cpp)
target_link_libraries(upwash_service_dds_tests PRIVATE upwash::service upwash::sim GTest::gtest_main)
target_compile_definitions(upwash_service_dds_tests PRIVATE
  UPWASH_UAV="$<TARGET_FILE:upwash-uav>"
  UPWASH_ESC="$<TARGET_FILE:upwash-esc>"
  UPWASH_WAKE="$<TARGET_FILE:upwash-wake>"
  UPWASH_CLOCK="$<TARGET_FILE:upwash-clock>"
  UPWASH_RECORDER="$<TARGET_FILE:upwash-recorder>")
add_dependencies(upwash_service_dds_tests upwash-uav upwash-esc upwash-wake upwash-clock upwash-recorder)
upwash_target_defaults(upwash_service_dds_tests)
foreach(suite ServiceFlags EscProcess PeerSilence ProgressTest ProgressBeforePublishing ServiceRuntime)
  add_test(NAME service.${suite}
           COMMAND ${_upwash_root}/tests/netns-run $<TARGET_FILE:upwash_service_dds_tests> --gtest_filter=${suite}.*)
  set_tests_properties(service.${suite} PROPERTIES LABELS "dds" TIMEOUT 120)
endforeach()
