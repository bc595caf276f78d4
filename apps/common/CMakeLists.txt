# ulc_app_common: what every program shares. default_params_dir() finds the parameter files
# from the program's own location (installed: <bindir>/../share/ulc/params; built: this source
# tree's params/), so no program depends on the working directory; version_text() is --version.
file(RELATIVE_PATH ULC_BIN_TO_DATA_DIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/ulc)
add_library(ulc_app_common STATIC data_dir.cpp version_text.cpp)
ulc_project_options(ulc_app_common)
target_link_libraries(ulc_app_common PUBLIC ulc::common)
target_compile_definitions(ulc_app_common PRIVATE
  ULC_BIN_TO_DATA_DIR="${ULC_BIN_TO_DATA_DIR}"
  ULC_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
