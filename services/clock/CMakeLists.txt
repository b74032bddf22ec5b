# services/clock: upwash-clock, the run's clock (docs/PROTOCOL.md).
add_executable(upwash-clock main.cpp clock_node.cpp)
target_link_libraries(upwash-clock PRIVATE upwash::service)
upwash_target_defaults(upwash-clock)
upwash_install_program(upwash-clock)
