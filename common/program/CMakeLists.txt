# common/program: what a program knows about itself: its version (--version) and where its
# installation keeps the data it ships (scenarios, DDS profiles, plot scripts) and its sibling
# programs. Added after common/dds, whose backend records the DDS vendor's version.
include(${PROJECT_SOURCE_DIR}/cmake/UpwashVersion.cmake)
upwash_write_build_info(${CMAKE_CURRENT_BINARY_DIR}/generated/upwash_build_info.hpp)

upwash_add_library(program src/paths.cpp src/version.cpp)
target_include_directories(upwash_program PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(upwash_program PRIVATE UPWASH_DATA_FROM_PROGRAM_DIR="${UPWASH_DATA_FROM_PROGRAM_DIR}")
