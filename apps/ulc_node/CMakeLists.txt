# ulc_node: the ULC on a CAN bus (SocketCAN or the virtual Pacifica), with LCM telemetry and
# LCM command input.

# The LCM types, telemetry publisher and command input are apps/lcm (added by the top level
# with ULC_WITH_LCM).

find_package(nlohmann_json 3 REQUIRED)

# Everything but main(), as a library the node tests and benchmarks link.
add_library(ulc_node_lib STATIC
  deadline_loop.cpp
  frame_recorder.cpp
  loop_timing.cpp
  node_loop.cpp
  node_params.cpp
  options.cpp
  realtime.cpp
  run_observer.cpp
  run_summary.cpp
  shutdown_signals.cpp
  sim_world.cpp
  telemetry_builder.cpp
  ulc_node.cpp)
ulc_project_options(ulc_node_lib)
ulc_lcm_target(ulc_node_lib)
target_link_libraries(ulc_node_lib PUBLIC
  ulc::lcm_io ulc::bridge ulc::core ulc::sim ulc::scenario ulc::scenario_sim ulc::can_io ulc::params
  ulc_app_common CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)

add_executable(ulc_node main.cpp)
ulc_project_options(ulc_node)
ulc_link_core_lto(ulc_node)
ulc_lcm_target(ulc_node)
target_link_libraries(ulc_node PRIVATE ulc_node_lib)
# The program is build/<preset>/apps/ulc_node, as scripts/demo.sh runs it.
set_target_properties(ulc_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
# --params defaults to the installed data directory, else this source tree's params/
# (apps/common/data_dir.hpp): the program runs from any working directory.
ulc_install_program(ulc_node)
