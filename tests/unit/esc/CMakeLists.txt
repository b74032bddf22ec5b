# Unit tests of common/esc.
upwash_add_test(upwash_esc_tests
  SOURCES test_classic_ekf_esc.cpp test_controllers.cpp test_difference_kalman_filter.cpp test_newton_raphson_esc.cpp
          test_perturbation_esc.cpp test_quadratic_fit.cpp test_quadratic_fit_esc.cpp test_safety_envelope.cpp
  LIBS upwash::esc)
