# ulc::scenario: scenario files (yaml-cpp, start-up only), the pure player that turns a
# scenario into the frames and events due at a given time, and the scorer that grades a run
# from the simulator's truth.
add_library(ulc_scenario
  scenario.cpp
  load.cpp
  player.cpp
  score.cpp)
add_library(ulc::scenario ALIAS ulc_scenario)
ulc_project_options(ulc_scenario)
target_link_libraries(ulc_scenario PUBLIC ulc::dbw ulc::params)
