# common/config: scenario files: parse, validate, explain errors.
add_library(upwash_config STATIC src/scenario.cpp)
add_library(upwash::config ALIAS upwash_config)
target_include_directories(upwash_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_config PUBLIC upwash::params upwash::aero upwash::esc upwash::flight PRIVATE yaml-cpp)
upwash_target_defaults(upwash_config)
