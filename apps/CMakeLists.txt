# Each program's build files go to <name>.dir so the program itself is build/<preset>/apps/<name>.
add_subdirectory(ulc_decode ulc_decode.dir)
add_subdirectory(ulc_node ulc_node.dir)
add_subdirectory(ulc_scenarios ulc_scenarios.dir)
add_subdirectory(ulc_fault_campaign ulc_fault_campaign.dir)
