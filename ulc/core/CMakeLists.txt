# ulc::core: the controller (issue 3). Interface only in this commit; the library follows.
add_library(ulc_core INTERFACE)
add_library(ulc::core ALIAS ulc_core)
target_link_libraries(ulc_core INTERFACE ulc::dbw ulc::params)
