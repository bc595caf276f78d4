# ulc_node: the ULC on a CAN bus (SocketCAN or the virtual Pacifica), with LCM telemetry.

# The telemetry types and publisher (apps/lcm) are built from here, the only user.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../lcm ${CMAKE_CURRENT_BINARY_DIR}/../lcm)
