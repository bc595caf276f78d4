# ulc::baseline: the twist controller the ULC is scored against (scenario suite, issue 6).
add_library(ulc_baseline twist_controller.cpp)
add_library(ulc::baseline ALIAS ulc_baseline)
ulc_project_options(ulc_baseline)
target_link_libraries(ulc_baseline PUBLIC ulc::core ulc::params)
ulc_install_library(ulc_baseline baseline PC_REQUIRES "ulc-core ulc-params")
