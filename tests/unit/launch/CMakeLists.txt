# tests/unit/launch: services/launch's parts that are units (which DDS profile a run gets).
upwash_add_test(upwash_launch_tests SOURCES test_profile.cpp LIBS upwash::launch_profile)
