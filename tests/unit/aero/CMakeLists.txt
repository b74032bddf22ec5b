# Unit tests of common/aero. The adaptive-quadrature reference uses Boost.Math (header-only).
find_package(Boost 1.71 REQUIRED)
upwash_add_test(upwash_aero_tests
  SOURCES test_formation_wake.cpp test_wake_model.cpp test_wake_options.cpp test_wake_quadrature.cpp
  LIBS upwash::aero Boost::headers)
