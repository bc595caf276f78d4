# The fault campaign (issue 10): every fault of the simulator, at speed and at rest, judged.
add_library(ulc_fault_campaign_lib campaign.cpp)
ulc_project_options(ulc_fault_campaign_lib)
target_link_libraries(ulc_fault_campaign_lib PUBLIC
  ulc::scenario ulc::scenario_sim ulc::bridge ulc::core ulc::sim ulc::params)

add_executable(ulc_fault_campaign main.cpp)
ulc_project_options(ulc_fault_campaign)
target_link_libraries(ulc_fault_campaign PRIVATE ulc_fault_campaign_lib CLI11::CLI11)
set_target_properties(ulc_fault_campaign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
target_compile_definitions(ulc_fault_campaign PRIVATE ULC_DEFAULT_PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
