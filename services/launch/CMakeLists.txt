# services/launch: upwash-launch, runs a scenario as separate processes (docs/PROTOCOL.md).
add_executable(upwash-launch main.cpp launcher.cpp)
target_link_libraries(upwash-launch PRIVATE upwash::service CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(upwash-launch PRIVATE UPWASH_DDS_PROFILE_DIR="${PROJECT_SOURCE_DIR}/deploy/dds")
upwash_target_defaults(upwash-launch)
