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
add_custom_target(ulc_lcm_gen ALL DEPENDS ${ULC_LCM_HEADERS})

# The same types for Python (always: lcm-gen needs nothing more) and, when a JDK and LCM's Java
# library (Debian's liblcm-java) are present, for Java as a jar lcm-spy can show.
set(ULC_LCM_PY_DIR ${CMAKE_CURRENT_BINARY_DIR}/python)
add_custom_command(
  OUTPUT ${ULC_LCM_PY_DIR}/ulc_lcm/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ULC_LCM_PY_DIR}
  COMMAND ${LCM_GEN} -p --ppath ${ULC_LCM_PY_DIR} ${ULC_LCM_SOURCES}
  DEPENDS ${ULC_LCM_SOURCES}
  COMMENT "lcm-gen: Python types from ulc_telemetry.lcm and ulc_command.lcm"
  VERBATIM)
add_custom_target(ulc_lcm_gen_python ALL DEPENDS ${ULC_LCM_PY_DIR}/ulc_lcm/__init__.py)

find_package(Java COMPONENTS Development QUIET)
find_file(ULC_LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java)
if(Java_FOUND AND ULC_LCM_JAR)
  set(ULC_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
  set(ULC_LCM_TYPES_JAR ${CMAKE_CURRENT_BINARY_DIR}/ulc_lcm_types.jar)
  add_custom_command(
    OUTPUT ${ULC_LCM_TYPES_JAR}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${ULC_LCM_JAVA_DIR}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ULC_LCM_JAVA_DIR}/src ${ULC_LCM_JAVA_DIR}/classes
    COMMAND ${LCM_GEN} -j --jpath ${ULC_LCM_JAVA_DIR}/src ${ULC_LCM_SOURCES}
    COMMAND ${CMAKE_COMMAND} -DJAVAC=${Java_JAVAC_EXECUTABLE} -DJAR=${Java_JAR_EXECUTABLE}
            -DCLASSPATH=${ULC_LCM_JAR} -DSRC=${ULC_LCM_JAVA_DIR}/src
            -DCLASSES=${ULC_LCM_JAVA_DIR}/classes -DOUT=${ULC_LCM_TYPES_JAR}
            -P ${PROJECT_SOURCE_DIR}/cmake/UlcJavaJar.cmake
    DEPENDS ${ULC_LCM_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/UlcJavaJar.cmake
    COMMENT "lcm-gen + javac: ulc_lcm_types.jar for lcm-spy"
    VERBATIM)
  add_custom_target(ulc_lcm_gen_java ALL DEPENDS ${ULC_LCM_TYPES_JAR})
  install(FILES ${ULC_LCM_TYPES_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
  set(ULC_LCM_JAVA ON CACHE INTERNAL "the Java LCM types are built")
else()
  message(STATUS "ulc: no JDK or no lcm.jar (Debian: liblcm-java): the Java LCM types for lcm-spy are not built")
  set(ULC_LCM_JAVA OFF CACHE INTERNAL "the Java LCM types are built")
endif()

# Installed: the definitions, the generated C++ headers (include/ulc_lcm/*.hpp) and Python
# package (share/ulc/python/ulc_lcm; put share/ulc/python on PYTHONPATH).
install(FILES ${ULC_LCM_SOURCES} DESTINATION ${CMAKE_INSTALL_DATADIR}/ulc/lcm)
install(DIRECTORY ${ULC_LCM_GEN_DIR}/ulc_lcm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${ULC_LCM_PY_DIR}/ulc_lcm DESTINATION ${CMAKE_INSTALL_DATADIR}/ulc/python)

add_library(ulc_lcm_types INTERFACE)
add_library(ulc::lcm_types ALIAS ulc_lcm_types)
add_dependencies(ulc_lcm_types ulc_lcm_gen)
# SYSTEM: the generated code uses C-style casts that our warnings would reject.
target_include_directories(ulc_lcm_types SYSTEM INTERFACE
  $<BUILD_INTERFACE:${ULC_LCM_GEN_DIR}>)
target_link_libraries(ulc_lcm_types INTERFACE PkgConfig::LCM)
ulc_install_library(ulc_lcm_types lcm_types PC_REQUIRES "lcm")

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
