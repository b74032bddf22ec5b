# services/uav: upwash-uav, one aircraft of the formation (docs/PROTOCOL.md).
add_executable(upwash-uav main.cpp uav_node.cpp fault_injection.cpp)
target_link_libraries(upwash-uav PRIVATE upwash::service upwash::sim)
upwash_target_defaults(upwash-uav)
upwash_install_program(upwash-uav)
