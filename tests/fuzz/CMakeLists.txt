# tests/fuzz: libFuzzer targets for the project's parsers of untrusted input, built with clang,
# ASan and UBSan (UPWASH_BUILD_FUZZ=ON, UPWASH_SANITIZE=ON; tests/fuzz/run makes that build and
# runs them). Not part of tests/run: a fuzzer's time is open-ended. Each target's seeds are the
# inputs tests/fuzz/run names; what a run finds goes into tests/corpus with the error it must give.
#
# upwash_add_fuzzer(NAME SOURCES... LIBS...): fuzz_NAME, linked with libFuzzer's main.
function(upwash_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  upwash_target_defaults(fuzz_${name})
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

upwash_add_fuzzer(scenario SOURCES fuzz_scenario.cpp LIBS upwash::config)
upwash_add_fuzzer(points SOURCES fuzz_points.cpp ${PROJECT_SOURCE_DIR}/services/lab/points_csv.cpp
                  LIBS upwash::aero upwash::params)
target_include_directories(fuzz_points PRIVATE ${PROJECT_SOURCE_DIR}/services/lab)
upwash_add_fuzzer(tuned SOURCES fuzz_tuned.cpp LIBS upwash::study upwash::config)

# Raw CDR through the built vendor's deserialiser (a DDS build only), and its seeds.
if(UPWASH_BUILD_DDS)
  upwash_add_fuzzer(cdr SOURCES fuzz_cdr.cpp LIBS upwash::dds)
  add_executable(fuzz_cdr_seeds fuzz_cdr_seeds.cpp)
  upwash_target_defaults(fuzz_cdr_seeds)
  target_link_libraries(fuzz_cdr_seeds PRIVATE upwash::dds)
  foreach(t fuzz_cdr fuzz_cdr_seeds)
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/dds)
  endforeach()
endif()
