# common/esc: EKF estimators over delayed differences, the three extremum seeking controllers
# (Newton-Raphson, classic EKF, perturbation) and the safety envelope every command passes.
add_library(upwash_esc STATIC
  src/dither.cpp
  src/safety_envelope.cpp
  src/dithered_seeker.cpp
  src/newton_raphson_esc.cpp
  src/classic_ekf_esc.cpp
  src/perturbation_esc.cpp
  src/controllers.cpp
)
add_library(upwash::esc ALIAS upwash_esc)
target_include_directories(upwash_esc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(upwash_esc PUBLIC upwash::params Eigen3::Eigen)
upwash_target_defaults(upwash_esc)
