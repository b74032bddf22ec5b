# Unit tests of common/params.
upwash_add_test(upwash_params_tests SOURCES test_numbers.cpp test_table.cpp LIBS upwash::params)
