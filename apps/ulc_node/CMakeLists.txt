# ulc_node: the ULC on a CAN bus (SocketCAN or the virtual Pacifica), with LCM telemetry.

# The telemetry types and publisher (apps/lcm) are built from here, the only user.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../lcm ${CMAKE_CURRENT_BINARY_DIR}/../lcm)

# Everything but main(), as a library the node tests link.
add_library(ulc_node_lib STATIC
  deadline_loop.cpp
  loop_timing.cpp
  options.cpp
  realtime.cpp
  shutdown_signals.cpp)
ulc_project_options(ulc_node_lib)
ulc_lcm_target(ulc_node_lib)
target_link_libraries(ulc_node_lib PUBLIC ulc::telemetry CLI11::CLI11)
