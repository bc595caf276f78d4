# ulc_node tests: loop plumbing, command line, telemetry (in-process on memq://, and across
# processes inside a private network namespace so nothing leaves the machine).

find_package(nlohmann_json 3 REQUIRED)

ulc_add_test(NAME test_node_plumbing
  SOURCES test_deadline_loop.cpp test_loop_timing.cpp test_options.cpp test_realtime.cpp
          test_shutdown_signals.cpp
  LIBS ulc_node_lib
  LABELS node)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): its anonymous-namespace kPeriod is
# defined by test_deadline_loop.cpp too.
set_source_files_properties(test_loop_timing.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

ulc_add_test(NAME test_lcm_io
  SOURCES test_telemetry.cpp test_command_input.cpp
  LIBS ulc::lcm_io
  LABELS node)
ulc_lcm_target(test_lcm_io)

# Publishes, receives and reads back telemetry logs for the cross-process tests.
add_executable(telemetry_probe telemetry_probe.cpp)
ulc_project_options(telemetry_probe)
ulc_lcm_target(telemetry_probe)
target_link_libraries(telemetry_probe PRIVATE ulc::lcm_io)

add_test(NAME telemetry_across_processes_in_private_netns
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/telemetry_netns_test.sh $<TARGET_FILE:telemetry_probe>)
set_tests_properties(telemetry_across_processes_in_private_netns PROPERTIES
  LABELS "node;netns" TIMEOUT 60)

# An autonomy stack on LCM for the cross-process test of the LCM command input.
add_executable(lcm_stack_probe lcm_stack_probe.cpp)
ulc_project_options(lcm_stack_probe)
ulc_lcm_target(lcm_stack_probe)
target_link_libraries(lcm_stack_probe PRIVATE ulc::lcm_types)

# Checks a ulc_node --record log: every line a frame, every frame decodes, EN=0 last.
add_executable(record_check record_check.cpp)
ulc_project_options(record_check)
target_link_libraries(record_check PRIVATE ulc::can_io ulc::dbw)

ulc_add_test(NAME test_node
  SOURCES test_node_cycle.cpp test_node_loop.cpp test_lcm_drive.cpp test_run_summary.cpp
          test_sim_world.cpp
  LIBS ulc_node_lib nlohmann_json::nlohmann_json
  LABELS node)
ulc_lcm_target(test_node)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): their anonymous-namespace kMs and
# kCycleNs are defined by test_node_cycle.cpp and test_lcm_drive.cpp too.
set_source_files_properties(test_node_loop.cpp test_sim_world.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

foreach(case sim_fast sigterm bad_can unknown_scenario bad_params no_lcm unwritable_summary
             unwritable_outputs telemetry_netns
             lcm_commands_netns lcm_unreachable_netns)
  add_test(NAME ulc_node_${case}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node_e2e_test.sh ${case} $<TARGET_FILE:ulc_node>
            $<TARGET_FILE:record_check> $<TARGET_FILE:telemetry_probe> ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE:ulc_decode> $<TARGET_FILE:lcm_stack_probe>)
  set_tests_properties(ulc_node_${case} PROPERTIES LABELS "node;e2e" TIMEOUT 120)
endforeach()
foreach(case telemetry_netns lcm_commands_netns lcm_unreachable_netns)
  set_tests_properties(ulc_node_${case} PROPERTIES LABELS "node;e2e;netns")
endforeach()

# --sim records start at a realistic, fixed epoch and convert with log2asc (issue 11).
add_test(NAME ulc_node_sim_record_epoch
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sim_record_epoch_test.sh $<TARGET_FILE:ulc_node>)
set_tests_properties(ulc_node_sim_record_epoch PROPERTIES LABELS "node;e2e" TIMEOUT 120)

# Where programs find their data, and --version (apps/common).
ulc_add_test(NAME test_app_common SOURCES test_data_dir.cpp LIBS ulc_app_common LABELS apps)
