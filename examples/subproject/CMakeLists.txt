# The second consumer: ULC as a subproject (add_subdirectory of a source tree; FetchContent
# with SOURCE_DIR or GIT_REPOSITORY works the same), not installed. Only ulc::core is used, so
# the apps, the simulator and LCM are switched off: yaml-cpp is then ULC's only dependency
# (scripts/test_install.sh configures this with every other package hidden, to prove it).
#
#   cmake -S examples/subproject -B build/subproject -DULC_SOURCE_DIR=$PWD
cmake_minimum_required(VERSION 3.22)
project(ulc_subproject_example LANGUAGES CXX)

set(ULC_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../.." CACHE PATH "the ULC source tree")
set(ULC_BUILD_APPS OFF CACHE BOOL "")
set(ULC_BUILD_SIM OFF CACHE BOOL "")
set(ULC_WITH_LCM OFF CACHE BOOL "")
# Tests and benchmarks are off by default in a subproject.
include(FetchContent)
FetchContent_Declare(ulc SOURCE_DIR ${ULC_SOURCE_DIR})
FetchContent_MakeAvailable(ulc)

add_executable(link_controller ../link_controller.cpp)
target_link_libraries(link_controller PRIVATE ulc::core)
target_compile_definitions(link_controller PRIVATE ULC_PARAMS_DIR="${ULC_SOURCE_DIR}/params")
target_compile_options(link_controller PRIVATE -Wall -Wextra -Werror)
