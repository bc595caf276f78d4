# The scenario runner (issue 6): closed loop + results as a library (also used by the suite's
# ctest and the benchmark), and the ulc_scenarios program.
find_package(nlohmann_json 3 REQUIRED)
add_library(ulc_scenario_runner closed_loop.cpp results.cpp goal_exceptions.cpp cars.cpp sweep.cpp)
ulc_project_options(ulc_scenario_runner)
target_link_libraries(ulc_scenario_runner PUBLIC
  ulc::scenario ulc::scenario_sim ulc::bridge ulc::core ulc::sim ulc::params nlohmann_json::nlohmann_json)

add_executable(ulc_scenarios main.cpp)
ulc_project_options(ulc_scenarios)
ulc_link_core_lto(ulc_scenarios)
target_link_libraries(ulc_scenarios PRIVATE ulc_scenario_runner ulc::baseline ulc::core ulc_app_common
                      CLI11::CLI11)
ulc_install_program(ulc_scenarios)
# The program is build/<preset>/apps/ulc_scenarios, like the other programs.
set_target_properties(ulc_scenarios PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
