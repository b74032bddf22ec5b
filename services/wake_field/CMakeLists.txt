# services/wake_field: upwash-wake, the wake-field service (docs/PROTOCOL.md).
add_executable(upwash-wake main.cpp wake_node.cpp)
target_link_libraries(upwash-wake PRIVATE upwash::service upwash::aero upwash::flight)
upwash_target_defaults(upwash-wake)
upwash_install_program(upwash-wake)
