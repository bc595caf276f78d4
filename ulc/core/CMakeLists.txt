# ulc::core: the controller (issue 3).
add_library(ulc_core INTERFACE)
add_library(ulc::core ALIAS ulc_core)
target_link_libraries(ulc_core INTERFACE ulc::dbw)
