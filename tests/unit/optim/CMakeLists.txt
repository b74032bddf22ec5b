# Unit tests of common/optim: optimisers against random search, reproducibility across
# thread counts, bounds, non-finite fitness, and the PIO/IPIO operators (eqs. (26), (27), (28), (29)).
upwash_add_test(upwash_optim_tests
  SOURCES
    test_support.hpp
    test_interface.cpp
    test_pigeon_operators.cpp
    test_robustness.cpp
    test_reproducibility.cpp
    test_versus_random_search.cpp
  LIBS upwash::optim)
