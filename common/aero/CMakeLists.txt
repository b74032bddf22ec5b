# common/aero: wake field (eqs. (1), (2), (3)), induced lift/drag (eqs. (4), (5)), superposition.
upwash_add_library(aero
  src/formation_wake.cpp src/gauss_legendre.cpp src/wake_model.cpp src/wake_options.cpp)
target_link_libraries(upwash_aero PUBLIC upwash::params Eigen3::Eigen)
