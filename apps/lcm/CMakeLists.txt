# The LCM side of ulc_node: the message types (lcm-gen turns the .lcm definitions into C++
# headers at build time, in the build tree, never committed), opening LCM, the telemetry
# publisher and the command input. Targets that use the types link ulc::lcm_types and call
# ulc_lcm_target() for the LCM library itself.

set(ULC_LCM_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ulc_telemetry.lcm
                    ${CMAKE_CURRENT_SOURCE_DIR}/ulc_command.lcm)
set(ULC_LCM_TYPES command_t limits_t references_t measurements_t speed_control_t outputs_t
                  report_t modes_t diagnostics_t loop_timing_t bus_t telemetry_t
                  ulc_command_t ulc_config_t)
set(ULC_LCM_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)

set(ULC_LCM_HEADERS)
foreach(type IN LISTS ULC_LCM_TYPES)
  list(APPEND ULC_LCM_HEADERS ${ULC_LCM_GEN_DIR}/ulc_lcm/${type}.hpp)
endforeach()

add_custom_command(
  OUTPUT ${ULC_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ULC_LCM_GEN_DIR}
  COMMAND ${LCM_GEN} -x --cpp-std c++11 --cpp-hpath ${ULC_LCM_GEN_DIR} ${ULC_LCM_SOURCES}
  DEPENDS ${ULC_LCM_SOURCES}
  COMMENT "lcm-gen: C++ types from ulc_telemetry.lcm and ulc_command.lcm"
  VERBATIM)
add_custom_target(ulc_lcm_gen DEPENDS ${ULC_LCM_HEADERS})

add_library(ulc_lcm_types INTERFACE)
add_library(ulc::lcm_types ALIAS ulc_lcm_types)
add_dependencies(ulc_lcm_types ulc_lcm_gen)
# SYSTEM: the generated code uses C-style casts that our warnings would reject.
target_include_directories(ulc_lcm_types SYSTEM INTERFACE ${ULC_LCM_GEN_DIR})

# open_lcm(); telemetry_t onto a channel, encoded into a buffer reserved up front; ULC commands
# and configs from two channels into the bridge's InputAssembler.
add_library(ulc_lcm_io
  command_input.cpp
  lcm_open.cpp
  telemetry_publisher.cpp)
add_library(ulc::lcm_io ALIAS ulc_lcm_io)
ulc_project_options(ulc_lcm_io)
ulc_lcm_target(ulc_lcm_io)
target_link_libraries(ulc_lcm_io PUBLIC ulc::lcm_types ulc::bridge)
