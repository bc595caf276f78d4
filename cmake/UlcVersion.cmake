# ulc/version.hpp, generated from project(VERSION) into the build tree's include/ (and installed
# with the headers): the one version number every program and the telemetry report.
set(ULC_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in
               ${ULC_GENERATED_INCLUDE_DIR}/ulc/version.hpp @ONLY)
