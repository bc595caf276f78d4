# ulc::core: the controller (issue 3). Pure: no I/O, no clocks, no allocation in step().
add_library(ulc_core
  accel_limiter.cpp
  command_intake.cpp
  output_guard.cpp
  controller.cpp
  gear_manager.cpp
  grade_estimator.cpp
  load_estimator.cpp
  speed_controller.cpp
  speed_estimator.cpp
  speed_reference.cpp
  steering_controller.cpp
  supervisor.cpp
  tracking_mode.cpp)
add_library(ulc::core ALIAS ulc_core)
ulc_project_options(ulc_core)
target_link_libraries(ulc_core PUBLIC ulc::dbw ulc::params)
ulc_install_library(ulc_core core PC_REQUIRES "ulc-dbw ulc-params")
