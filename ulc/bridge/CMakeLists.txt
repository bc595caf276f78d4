# ulc::bridge: CAN frames <-> the controller's Inputs/Outputs (decode, keep the latest, ages;
# encode what the step decided). Pure and allocation-free, like the core.
add_library(ulc_bridge
  input_assembler.cpp
  output_encoder.cpp)
add_library(ulc::bridge ALIAS ulc_bridge)
ulc_project_options(ulc_bridge)
target_link_libraries(ulc_bridge PUBLIC ulc::core ulc::dbw)
ulc_install_library(ulc_bridge bridge PC_REQUIRES "ulc-core ulc-dbw")
