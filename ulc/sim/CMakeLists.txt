# ulc::sim: the virtual Pacifica. Vehicle dynamics (Eigen for the lateral state) and the DBW
# modules' behaviour, speaking CAN frames through the dbw codec. No clocks, no I/O.
add_library(ulc_sim STATIC
  steering_actuator.cpp
  longitudinal.cpp
  lateral.cpp
  modules.cpp
  driver.cpp
  fault_injector.cpp
  virtual_pacifica.cpp
  virtual_pacifica_reports.cpp)
add_library(ulc::sim ALIAS ulc_sim)
ulc_project_options(ulc_sim)
target_link_libraries(ulc_sim PUBLIC ulc::dbw ulc::params Eigen3::Eigen)
ulc_install_library(ulc_sim sim PC_REQUIRES "ulc-dbw ulc-params eigen3")
