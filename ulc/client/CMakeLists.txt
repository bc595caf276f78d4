# ulc::client: the autonomy stack's side of a ULC on the bus. A command in physical units into
# 0x076 (50 Hz) and 0x077 (5 Hz, at once on a change); 0x078 into a report with its age. Pure
# and allocation-free, like the core.
add_library(ulc_client client.cpp)
add_library(ulc::client ALIAS ulc_client)
ulc_project_options(ulc_client)
target_link_libraries(ulc_client PUBLIC ulc::dbw)
ulc_install_library(ulc_client client PC_REQUIRES "ulc-dbw")
