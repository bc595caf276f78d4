# Filled in by its issue.
add_subdirectory(ulc_node)
add_subdirectory(ulc_scenarios)
