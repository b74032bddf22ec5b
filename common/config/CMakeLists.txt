# common/config: scenario files: parse, validate, explain errors.
upwash_add_library(config src/scenario.cpp)
target_link_libraries(upwash_config PUBLIC upwash::params upwash::aero upwash::esc upwash::flight PRIVATE yaml-cpp)
