cmake_minimum_required(VERSION 3.22)
# The one version number of ULC: ulc/version.hpp (ULC_VERSION), every program's --version,
# ulc_node's summary and telemetry, ulcConfigVersion.cmake and the pkg-config files.
project(ulc VERSION 0.1.0 DESCRIPTION "Universal Lat/Lon Controller for drive-by-wire cars" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What to build (docs/architecture.md, "Build options"). Tests and benchmarks default to off when
# ULC is a subproject (add_subdirectory / FetchContent) of another build.
option(ULC_BUILD_TESTS "Build the GoogleTest suites (needs the apps, the simulator and LCM)" ${PROJECT_IS_TOP_LEVEL})
option(ULC_BUILD_BENCH "Build the Google Benchmark programs (needs the apps and the simulator)" ${PROJECT_IS_TOP_LEVEL})
option(ULC_BUILD_APPS "Build the programs ulc_decode, ulc_scenarios and (with LCM) ulc_node" ON)
option(ULC_BUILD_SIM "Build the virtual Pacifica ulc::sim and ulc::scenario_sim (needs Eigen)" ON)
option(ULC_WITH_LCM "Build the LCM telemetry and command types (needs LCM; ulc_node needs it)" ON)
option(ULC_BUILD_PYTHON "Build the ulc Python package (pybind11; docs/python.md; needs the apps and the simulator)" ${PROJECT_IS_TOP_LEVEL})
# One compiler run per test executable (and one for the Python bindings) instead of one per
# source: each test source re-parses GoogleTest and the project's headers (docs/reliability.md,
# "CI and its budget"). OFF compiles every source on its own (a quicker rebuild of one edited test).
option(ULC_UNITY_BUILD_TESTS "Unity-build the test executables and the Python bindings" ON)
option(ULC_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang; the fuzz preset)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(UlcTargets)
include(UlcVersion)

if(ULC_BUILD_TESTS AND NOT (ULC_BUILD_APPS AND ULC_BUILD_SIM AND ULC_WITH_LCM))
  message(FATAL_ERROR "ULC_BUILD_TESTS needs ULC_BUILD_APPS, ULC_BUILD_SIM and ULC_WITH_LCM; "
                      "pass -DULC_BUILD_TESTS=OFF for a smaller build")
endif()
if(ULC_BUILD_PYTHON AND NOT (ULC_BUILD_APPS AND ULC_BUILD_SIM))
  message(FATAL_ERROR "ULC_BUILD_PYTHON needs ULC_BUILD_APPS and ULC_BUILD_SIM; "
                      "pass -DULC_BUILD_PYTHON=OFF for a smaller build")
endif()
if(ULC_BUILD_BENCH AND NOT (ULC_BUILD_APPS AND ULC_BUILD_SIM AND ULC_WITH_LCM))
  message(FATAL_ERROR "ULC_BUILD_BENCH needs ULC_BUILD_APPS, ULC_BUILD_SIM and ULC_WITH_LCM; "
                      "pass -DULC_BUILD_BENCH=OFF for a smaller build")
endif()

# Third-party packages, all from Debian (scripts/setup.sh installs them), each found only when
# something being built needs it: ulc::core and ulc::dbw need yaml-cpp alone.
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
if(ULC_BUILD_SIM)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
if(ULC_BUILD_APPS)
  find_package(CLI11 REQUIRED)
endif()
if(ULC_WITH_LCM)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
  find_program(LCM_GEN lcm-gen REQUIRED)
endif()

add_subdirectory(ulc/common)
add_subdirectory(ulc/dbw)
add_subdirectory(ulc/params)
add_subdirectory(ulc/core)
add_subdirectory(ulc/scenario)
add_subdirectory(ulc/baseline)
add_subdirectory(ulc/bridge)
add_subdirectory(ulc/client)
if(ULC_BUILD_SIM)
  add_subdirectory(ulc/sim)
endif()
add_subdirectory(can_io)
if(ULC_WITH_LCM)
  add_subdirectory(apps/lcm)
endif()
if(ULC_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(ULC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(ULC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(ULC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# After enable_testing(): python/ registers its pytest run with ctest.
if(ULC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(UlcInstall)
