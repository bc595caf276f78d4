cmake_minimum_required(VERSION 3.22)
project(ulc VERSION 0.1.0 DESCRIPTION "Universal Lat/Lon Controller for drive-by-wire cars" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ULC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ULC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ULC_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang; the fuzz preset)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(UlcTargets)

# Third-party packages, all from Debian (scripts/setup.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)

add_subdirectory(ulc/common)
add_subdirectory(ulc/dbw)
add_subdirectory(ulc/params)
add_subdirectory(ulc/core)
add_subdirectory(ulc/scenario)
add_subdirectory(ulc/baseline)
add_subdirectory(ulc/bridge)
add_subdirectory(ulc/sim)
add_subdirectory(can_io)
add_subdirectory(apps)

if(ULC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(ULC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(ULC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
