# common/flight: aircraft models (autopilots) and leader paths.
upwash_add_library(flight src/autopilot.cpp src/fail_safe.cpp src/follower.cpp src/leader_path.cpp)
target_link_libraries(upwash_flight PUBLIC upwash::aero Eigen3::Eigen)
