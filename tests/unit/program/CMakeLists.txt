# tests/unit/program: common/program (--version text, data folder lookup).
upwash_add_test(upwash_program_tests SOURCES test_paths.cpp test_version.cpp LIBS upwash::program)
set(_vendor none)
if(UPWASH_BUILD_DDS)
  set(_vendor ${UPWASH_DDS_VENDOR})
endif()
target_compile_definitions(upwash_program_tests PRIVATE UPWASH_EXPECTED_VERSION="${PROJECT_VERSION}"
                                                        UPWASH_EXPECTED_VENDOR="${_vendor}")
