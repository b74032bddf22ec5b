# services/esc: upwash-esc, one follower's extremum seeking controller (docs/PROTOCOL.md).
add_executable(upwash-esc main.cpp esc_node.cpp)
target_link_libraries(upwash-esc PRIVATE upwash::service upwash::sim)
upwash_target_defaults(upwash-esc)
upwash_install_program(upwash-esc)
