# services/launch: upwash-launch, runs a scenario as separate processes (docs/PROTOCOL.md).
add_executable(upwash-launch main.cpp launcher.cpp)
target_link_libraries(upwash-launch PRIVATE upwash::service CLI11::CLI11 nlohmann_json::nlohmann_json)
upwash_target_defaults(upwash-launch)
target_link_libraries(upwash-launch PRIVATE upwash::program)  # --version; the DDS profiles and programs beside it
upwash_install_program(upwash-launch)
