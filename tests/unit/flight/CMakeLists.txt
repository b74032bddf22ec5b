# Unit tests of common/flight.
upwash_add_test(upwash_flight_tests SOURCES test_autopilot.cpp test_fail_safe.cpp test_follower.cpp test_leader_path.cpp LIBS upwash::flight)
