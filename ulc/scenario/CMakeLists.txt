# ulc::scenario: scenario files (yaml-cpp, start-up only), the pure player that turns a
# scenario into the frames and events due at a given time, and the scorer that grades a run
# from the simulator's truth.
add_library(ulc_scenario
  scenario.cpp
  load.cpp
  player.cpp
  ideal_reference.cpp
  score.cpp)
add_library(ulc::scenario ALIAS ulc_scenario)
ulc_project_options(ulc_scenario)
target_link_libraries(ulc_scenario PUBLIC ulc::dbw ulc::params)
ulc_install_library(ulc_scenario scenario PC_REQUIRES "ulc-dbw ulc-params")

# ulc::scenario_sim: a scenario's events carried out by the virtual Pacifica (shared by the
# scenario runner and ulc_node --sim).
if(ULC_BUILD_SIM)
  add_library(ulc_scenario_sim sim_program.cpp)
  add_library(ulc::scenario_sim ALIAS ulc_scenario_sim)
  ulc_project_options(ulc_scenario_sim)
  target_link_libraries(ulc_scenario_sim PUBLIC ulc::scenario ulc::sim)
  ulc_install_library(ulc_scenario_sim scenario_sim PC_REQUIRES "ulc-scenario ulc-sim")
endif()
