# services/launch: upwash-launch, runs a scenario as separate processes (docs/PROTOCOL.md).
# The one place that decides which DDS profile a run's processes get (also the DDS bench's), and
# the deployment file that spreads a run over hosts.
add_library(upwash_launch_profile STATIC profile.cpp deployment.cpp)
add_library(upwash::launch_profile ALIAS upwash_launch_profile)
target_include_directories(upwash_launch_profile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(upwash_launch_profile PUBLIC upwash::dds upwash::program upwash::service PRIVATE yaml-cpp)
upwash_target_defaults(upwash_launch_profile)

add_executable(upwash-launch main.cpp launcher.cpp)
target_link_libraries(upwash-launch PRIVATE upwash::launch_profile)
target_link_libraries(upwash-launch PRIVATE upwash::service CLI11::CLI11 nlohmann_json::nlohmann_json)
upwash_target_defaults(upwash-launch)
target_link_libraries(upwash-launch PRIVATE upwash::program)  # --version; the DDS profiles and programs beside it
upwash_install_program(upwash-launch)
