# common/aero: wake field (eqs 1-3), induced lift/drag (eqs 4-5), superposition.
add_library(upwash_aero STATIC
  src/formation_wake.cpp
  src/gauss_legendre.cpp
  src/wake_model.cpp
  src/wake_options.cpp)
add_library(upwash::aero ALIAS upwash_aero)
target_include_directories(upwash_aero PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(upwash_aero PUBLIC upwash::params Eigen3::Eigen)
target_compile_features(upwash_aero PUBLIC cxx_std_20)
upwash_target_defaults(upwash_aero)
