# ulc::dbw: the wire protocol (message structs; codec to come with issue 2).
add_library(ulc_dbw INTERFACE)
add_library(ulc::dbw ALIAS ulc_dbw)
target_link_libraries(ulc_dbw INTERFACE ulc::common)
