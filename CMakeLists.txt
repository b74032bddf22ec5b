# upwash: extremum seeking for close-formation flight, as DDS-distributed services.
cmake_minimum_required(VERSION 3.22)
project(upwash VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UPWASH_WERROR "Treat compiler warnings as errors (on in the test build)" OFF)
option(UPWASH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(UPWASH_BUILD_TESTS "Build unit tests" ON)
option(UPWASH_BUILD_BENCH "Build benchmarks" ON)
option(UPWASH_BUILD_DDS "Build the DDS layer and services" ON)
option(UPWASH_BUILD_LAB "Build upwash-lab, the offline CLI (tests/run's sanitizer build leaves it out)" ON)
option(UPWASH_BUILD_SLOW_TESTS "Build the unit tests labelled slow (tests/run's sanitizer pass skips them)" ON)
option(UPWASH_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; tests/fuzz/run)" OFF)
# A second vendor's test build needs only what touches DDS: the other unit tests do not depend on
# the vendor and already ran in the first vendor's build (tests/run).
option(UPWASH_TESTS_DDS_ONLY "Build only the unit tests of dds, service and launch" OFF)
# The vendor list lives in common/dds/VENDORS (one per line, the first the default).
file(STRINGS ${PROJECT_SOURCE_DIR}/common/dds/VENDORS UPWASH_DDS_VENDORS REGEX "^[a-z]")
list(GET UPWASH_DDS_VENDORS 0 _upwash_default_vendor)
set(UPWASH_DDS_VENDOR "${_upwash_default_vendor}" CACHE STRING "DDS vendor, one of common/dds/VENDORS")

include(cmake/UpwashTargets.cmake)
include(cmake/UpwashInstall.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(common)
add_subdirectory(services)
if(TARGET upwash-launch)
  upwash_link_siblings(upwash-launch)  # the build tree's upwash-launch finds them as PREFIX/bin's does
endif()
include(cmake/UpwashPackage.cmake)

if(UPWASH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
