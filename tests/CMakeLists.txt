add_subdirectory(params)
add_subdirectory(dbw)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(can_io)
add_subdirectory(apps)
add_subdirectory(scenario)
add_subdirectory(baseline)
add_subdirectory(bridge)
add_subdirectory(client)

# The installed package as a consumer sees it: install, find_package(ulc) examples, a
# FetchContent consumer with yaml-cpp alone (scripts/test_install.sh). Not under sanitizers or
# coverage: the consumers would need the same flags to link the instrumented libraries (the dev
# and release builds run it).
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize|--coverage")
  add_test(NAME install.consumers
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.consumers PROPERTIES LABELS "install" TIMEOUT 600 COST 40)
endif()

# Behaviour golden: every scenario's trace, scores and `ulc_node --sim --record` log, compared
# by checksum with tests/data/behaviour_golden.txt (scripts/behaviour_golden.sh says how to
# regenerate it when behaviour changes on purpose: scripts/behaviour_golden.sh --update). The
# traces and scores are those of scenario_suite_goal's run (fixture scenario_suite,
# tests/scenario/CMakeLists.txt): the suite runs once for both tests; when that test fails, ctest
# reports this one as not run.
add_test(NAME behaviour_golden
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/behaviour_golden.sh --suite ${CMAKE_BINARY_DIR}/scenario_suite
          ${CMAKE_BINARY_DIR})
# COST (here and on the other long tests: the seconds they took in CI's coverage step): ctest -j
# starts the longest tests first even on a fresh clone, which has no CTestCostData.txt yet, so
# no long test starts last and ends the run alone on one core.
set_tests_properties(behaviour_golden PROPERTIES LABELS "behaviour;e2e" TIMEOUT 600 COST 80
  FIXTURES_REQUIRED scenario_suite)
