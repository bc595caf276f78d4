# ulc::core: the controller (issue 3). Pure: no I/O, no clocks, no allocation in step().
add_library(ulc_core
  accel_limiter.cpp
  command_intake.cpp
  output_guard.cpp
  controller.cpp
  gear_manager.cpp
  grade_estimator.cpp
  load_estimator.cpp
  speed_controller.cpp
  speed_estimator.cpp
  speed_reference.cpp
  steering_controller.cpp
  supervisor.cpp
  tracking_mode.cpp)
add_library(ulc::core ALIAS ulc_core)
ulc_project_options(ulc_core)
target_link_libraries(ulc_core PUBLIC ulc::dbw ulc::params)
ulc_install_library(ulc_core core PC_REQUIRES "ulc-dbw ulc-params")

# Optimised GCC builds: the core's objects carry GCC's LTO bytecode next to their machine code
# (fat objects: an ordinary link uses the machine code, at no cost). A program whose step cost
# matters calls ulc_link_core_lto(target): its link then optimises the core's files as one, so
# the step's stages inline across them (callgrind, BM_StepCruising: 4,025 -> 3,393 instructions
# per step; docs/performance.md). The arithmetic is unchanged: the same IEEE operations in the
# same order (x86-64's baseline has no FMA to contract into), so the behaviour golden holds.
# The bytecode is GCC-version specific: -DULC_CORE_LTO=OFF for a library that other compilers'
# -flto links will read.
option(ULC_CORE_LTO "Link-time optimise ulc::core into the programs that ask for it (GCC, optimised builds)" ON)
set(ULC_CORE_LTO_ACTIVE OFF)
if(ULC_CORE_LTO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE
   AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(ULC_CORE_LTO_ACTIVE ON)
  target_compile_options(ulc_core PRIVATE -flto=auto -ffat-lto-objects)
endif()
set(ULC_CORE_LTO_ACTIVE ${ULC_CORE_LTO_ACTIVE} CACHE INTERNAL "ulc::core carries LTO bytecode")
function(ulc_link_core_lto target)
  if(ULC_CORE_LTO_ACTIVE)
    target_link_options(${target} PRIVATE -flto=auto)
  endif()
endfunction()
