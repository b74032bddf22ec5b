# common/params: the lowest library. Strict number parsing, enum word tables and declarative
# parameter tables (key, member, unit, default, range, help) that every library's settings use.
add_library(upwash_params STATIC src/numbers.cpp src/table.cpp)
add_library(upwash::params ALIAS upwash_params)
target_include_directories(upwash_params PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_params PUBLIC Eigen3::Eigen)
target_compile_features(upwash_params PUBLIC cxx_std_20)
upwash_target_defaults(upwash_params)
