# Unit tests of common/params.
upwash_add_test(upwash_params_numbers_test SOURCES test_numbers.cpp LIBS upwash::params)
upwash_add_test(upwash_params_table_test SOURCES test_table.cpp LIBS upwash::params)
