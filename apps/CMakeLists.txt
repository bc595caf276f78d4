# What every program shares: the data directory it finds its parameters in, and --version.
add_subdirectory(common common.dir)

# Each program's build files go to <name>.dir so the program itself is build/<preset>/apps/<name>.
add_subdirectory(ulc_decode ulc_decode.dir)
if(ULC_WITH_LCM AND ULC_BUILD_SIM)
  add_subdirectory(ulc_node ulc_node.dir)
else()
  message(STATUS "ulc: ulc_node is not built (it needs ULC_WITH_LCM and ULC_BUILD_SIM)")
endif()
if(ULC_BUILD_SIM)
  add_subdirectory(ulc_scenarios ulc_scenarios.dir)
  add_subdirectory(ulc_fault_campaign ulc_fault_campaign.dir)
else()
  message(STATUS "ulc: ulc_scenarios is not built (it needs ULC_BUILD_SIM)")
endif()
