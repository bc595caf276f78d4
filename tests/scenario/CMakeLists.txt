ulc_add_test(NAME test_scenario SOURCES test_load.cpp test_player.cpp test_score.cpp LIBS ulc::scenario LABELS scenario)
# No unity build (ULC_UNITY_BUILD_TESTS): its three sources each define the anonymous-namespace
# helper from_text().
set_target_properties(test_scenario PROPERTIES UNITY_BUILD OFF)
ulc_add_test(NAME test_scenario_runner SOURCES test_closed_loop.cpp
  LIBS ulc_scenario_runner ulc::baseline LABELS scenario)

# The suite's goal (issue 6): on every scenario the ULC has at most half the baseline's RMS speed
# and yaw-rate errors (where they apply), zero limit violations, its true acceleration within
# LIN_ACCEL / LIN_DECEL + 0.15 m/s^2, and passes the scenario's checks; except for the
# comparisons listed in params/goal_exceptions.yaml (out of reach without breaking a limit),
# which must stay within their bounds, and fail the test once they meet the goal (remove them).
# Its traces and JSON (build/scenario_suite/) are the ULC runs behaviour_golden checks: the
# fixture scenario_suite runs the suite once for both tests (under coverage it is the longest
# test), and `ctest -R behaviour_golden` runs this test first.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/scenario_suite)
add_test(NAME scenario_suite_goal
  COMMAND ulc_scenarios --goal --goal-exceptions params/goal_exceptions.yaml --quiet
          --json ${PROJECT_BINARY_DIR}/scenario_suite/results.json
          --trace-dir ${PROJECT_BINARY_DIR}/scenario_suite/trace
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scenario_suite_goal PROPERTIES LABELS "scenario;suite" TIMEOUT 900 COST 240
  FIXTURES_SETUP scenario_suite)

# Every write of ulc_scenarios is checked (issue 10): exit 2 naming the file or stdout.
add_test(NAME ulc_scenarios_unwritable_outputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ulc_scenarios_outputs_test.sh $<TARGET_FILE:ulc_scenarios>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(ulc_scenarios_unwritable_outputs PROPERTIES LABELS "scenario" TIMEOUT 120)

ulc_add_test(NAME test_scenario_sim SOURCES test_sim_program.cpp
  LIBS ulc::scenario_sim ulc::params LABELS scenario)

# The fault campaign (docs/reliability.md): every fault at speed and at rest, judged; fails when
# any case fails. The table in docs/reliability.md comes from the same program (--markdown).
add_test(NAME fault_campaign COMMAND ulc_fault_campaign)
set_tests_properties(fault_campaign PROPERTIES LABELS "scenario;faults" TIMEOUT 600 COST 45)

# The robustness sweep's mode, on a small subset (the full sweep is a benchmark-style program,
# docs/robustness.md): the empty and the full car on two launch-heavy scenarios must meet the
# goal of issue 9.
add_test(NAME robustness_sweep_smoke
  COMMAND ulc_scenarios --cars tests/data/robustness_cars.yaml --goal --quiet speed_steps hill_start_hold
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(robustness_sweep_smoke PROPERTIES LABELS "scenario;suite" TIMEOUT 900 COST 40)

# docs/results.md's documented command reproduces its tables exactly (on a copy of the file).
add_test(NAME results_md_reproduces
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_results_md.sh $<TARGET_FILE:ulc_scenarios>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(results_md_reproduces PROPERTIES LABELS "scenario;suite;docs" TIMEOUT 900)
