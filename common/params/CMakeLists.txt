# common/params: the lowest library. Strict number parsing, enum word tables and declarative
# parameter tables (key, member, unit, default, range, help) that every library's settings use.
upwash_add_library(params src/numbers.cpp src/table.cpp)
target_link_libraries(upwash_params PUBLIC Eigen3::Eigen)
