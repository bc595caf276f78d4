# ulc::common: the CAN frame type shared by everything, and the generated ulc/version.hpp.
add_library(ulc_common INTERFACE)
add_library(ulc::common ALIAS ulc_common)
target_include_directories(ulc_common INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${ULC_GENERATED_INCLUDE_DIR}>)
target_compile_features(ulc_common INTERFACE cxx_std_17)
ulc_install_library(ulc_common common)
