add_executable(bench_scenario bench_scenario.cpp)
ulc_project_options(bench_scenario)
ulc_link_core_lto(bench_scenario)
target_link_libraries(bench_scenario PRIVATE ulc_scenario_runner ulc::baseline ulc::core ulc_app_common
                      benchmark::benchmark)
