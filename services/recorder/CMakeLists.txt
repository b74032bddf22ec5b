# services/recorder: upwash-recorder, writes a run folder from the topics (docs/PROTOCOL.md).
add_executable(upwash-recorder main.cpp recorder_node.cpp)
target_link_libraries(upwash-recorder PRIVATE upwash::service upwash::sim)
upwash_target_defaults(upwash-recorder)
upwash_install_program(upwash-recorder)
