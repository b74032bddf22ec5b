# How every upwash target is made: upwash_add_library for the libraries of common/, and
# upwash_target_defaults (warnings, -Werror in the test build) for every target. The C++
# standard is set once, for every target, by CMAKE_CXX_STANDARD in the top-level CMakeLists.txt.

# upwash_add_library(NAME SOURCES...): common/NAME's library upwash_NAME (alias upwash::NAME),
# STATIC, with its include/ folder public and the project's warnings.
function(upwash_add_library name)
  add_library(upwash_${name} STATIC ${ARGN})
  add_library(upwash::${name} ALIAS upwash_${name})
  target_include_directories(upwash_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  upwash_target_defaults(upwash_${name})
endfunction()

# upwash_target_defaults(TARGET): warning flags (and -Werror with UPWASH_WERROR).
function(upwash_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(UPWASH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(UPWASH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The fuzz build (tests/fuzz/run): every object instrumented for libFuzzer's coverage, clang only.
if(UPWASH_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "UPWASH_BUILD_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
