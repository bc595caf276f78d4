# ulc_node tests: loop plumbing, command line, telemetry (in-process on memq://, and across
# processes inside a private network namespace so nothing leaves the machine).

ulc_add_test(NAME test_node_plumbing
  SOURCES test_deadline_loop.cpp test_loop_timing.cpp test_options.cpp test_realtime.cpp
          test_shutdown_signals.cpp
  LIBS ulc_node_lib
  LABELS node)

ulc_add_test(NAME test_telemetry
  SOURCES test_telemetry.cpp
  LIBS ulc::telemetry
  LABELS node)
ulc_lcm_target(test_telemetry)

# Publishes, receives and reads back telemetry logs for the cross-process tests.
add_executable(telemetry_probe telemetry_probe.cpp)
ulc_project_options(telemetry_probe)
ulc_lcm_target(telemetry_probe)
target_link_libraries(telemetry_probe PRIVATE ulc::telemetry)

add_test(NAME telemetry_across_processes_in_private_netns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/telemetry_netns_test.sh $<TARGET_FILE:telemetry_probe>)
set_tests_properties(telemetry_across_processes_in_private_netns PROPERTIES
  LABELS "node;netns" TIMEOUT 60)
