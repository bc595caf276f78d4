# ulc::params: YAML parameter files into plain structs (start-up only, never in a step).
add_library(ulc_params
  yaml_fields.cpp
  load_vehicle.cpp
  load_sim.cpp
  load_controller.cpp)
add_library(ulc::params ALIAS ulc_params)
ulc_project_options(ulc_params)
target_link_libraries(ulc_params PUBLIC yaml-cpp)
ulc_install_library(ulc_params params PC_REQUIRES "yaml-cpp")
