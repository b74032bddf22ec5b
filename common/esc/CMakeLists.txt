# common/esc: EKF estimators over delayed differences, the three extremum seeking controllers
# (Newton-Raphson, classic EKF, perturbation), the quadratic peak seeker (qls) and the safety envelope every command passes.
upwash_add_library(esc
  src/dither.cpp src/safety_envelope.cpp src/dithered_seeker.cpp src/newton_raphson_esc.cpp
  src/classic_ekf_esc.cpp src/perturbation_esc.cpp src/quadratic_fit.cpp src/quadratic_fit_esc.cpp src/controllers.cpp)
target_include_directories(upwash_esc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(upwash_esc PUBLIC upwash::params Eigen3::Eigen)
