include(GoogleTest)
# Naming: tests/unit/<folder> mirrors common/<folder>; one test_<unit>.cpp per unit; one gtest
# executable per folder, upwash_<folder>_tests (upwash_<folder>_dds_tests for the suites that run
# in a network namespace, upwash_<folder>_slow_tests for those labelled slow); a helper process
# is upwash_<folder>_<what> (upwash_dds_peer).
#
# upwash_add_test(name SOURCES... LIBS... [LABELS...]): one gtest executable, its tests discovered.
function(upwash_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  upwash_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  if(T_LABELS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

set(unit_dirs params aero esc flight config sim study optim program)
if(UPWASH_TESTS_DDS_ONLY)
  set(unit_dirs "")
endif()
if(UPWASH_BUILD_DDS)
  list(APPEND unit_dirs dds service launch)
endif()
foreach(dir ${unit_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
