# Unit tests of common/esc: one executable per unit.
upwash_add_test(upwash_esc_difference_kalman_filter_test SOURCES difference_kalman_filter_test.cpp LIBS upwash::esc)
upwash_add_test(upwash_esc_newton_raphson_esc_test SOURCES newton_raphson_esc_test.cpp LIBS upwash::esc)
upwash_add_test(upwash_esc_classic_ekf_esc_test SOURCES classic_ekf_esc_test.cpp LIBS upwash::esc)
upwash_add_test(upwash_esc_perturbation_esc_test SOURCES perturbation_esc_test.cpp LIBS upwash::esc)
upwash_add_test(upwash_esc_safety_envelope_test SOURCES safety_envelope_test.cpp LIBS upwash::esc)
upwash_add_test(upwash_esc_controllers_test SOURCES test_controllers.cpp LIBS upwash::esc)
