# `cmake --install`: headers, libraries (exported as ulc::<name>, see ulc_install_library),
# programs, parameter files and scenarios, the DBC, the LCM definitions and generated types,
# the systemd unit, ulcConfig.cmake with its version file, and the license.
#
#   <prefix>/include/ulc/..., include/can_io/..., include/ulc/version.hpp, include/ulc_lcm/*.hpp
#   <prefix>/lib/libulc_*.a, lib/pkgconfig/ulc-*.pc, lib/cmake/ulc/ulcConfig.cmake
#   <prefix>/bin/ulc_node, ulc_decode, ulc_scenarios
#   <prefix>/share/ulc/params/ (pacifica.yaml, controller.yaml, ..., scenarios/)
#   <prefix>/share/ulc/dbc/pacifica_dbw.dbc, share/ulc/lcm/*.lcm, share/ulc/python/ulc_lcm/
#   <prefix>/share/ulc/python/ulc/ (the Python package, python/CMakeLists.txt, when built)
#   <prefix>/share/java/ulc_lcm_types.jar (with a JDK and liblcm-java)
#   <prefix>/lib/systemd/system/ulc_node@.service
#   <prefix>/share/doc/ulc/ (LICENSE, CHANGELOG.md, README.md, docs/*.md, examples/)
include(CMakePackageConfigHelpers)

set(ULC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ulc)
set(ULC_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/ulc)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/ulc/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ulc
        FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/can_io/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/can_io
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${ULC_GENERATED_INCLUDE_DIR}/ulc/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ulc)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/params/ DESTINATION ${ULC_INSTALL_DATADIR}/params)
install(FILES ${PROJECT_SOURCE_DIR}/ulc/dbw/pacifica_dbw.dbc DESTINATION ${ULC_INSTALL_DATADIR}/dbc)

if(ULC_BUILD_APPS AND ULC_WITH_LCM AND ULC_BUILD_SIM)
  # The unit names the installed program, so it is written at install time, for the prefix
  # being installed to (cmake --install --prefix), then installed.
  install(CODE "
    set(ULC_UNIT_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    set(ULC_UNIT_DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
    configure_file(${PROJECT_SOURCE_DIR}/deploy/ulc_node@.service.in
                   ${PROJECT_BINARY_DIR}/deploy/ulc_node@.service @ONLY)")
  install(FILES ${PROJECT_BINARY_DIR}/deploy/ulc_node@.service
          DESTINATION lib/systemd/system)
  install(FILES ${PROJECT_SOURCE_DIR}/deploy/ulc_node.default
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/ulc/examples)
endif()

install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/CHANGELOG.md
              ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md")

# find_package(ulc): the exported targets, their dependencies, and where the data is.
get_property(ULC_INSTALLED_LIBRARIES GLOBAL PROPERTY ULC_INSTALLED_LIBRARIES)
set(ULC_COMPONENTS)
foreach(t IN LISTS ULC_INSTALLED_LIBRARIES)
  string(REPLACE "ulc::" "" c ${t})
  list(APPEND ULC_COMPONENTS ${c})
endforeach()
string(REPLACE ";" " " ULC_COMPONENTS_TEXT "${ULC_COMPONENTS}")
install(EXPORT ulcTargets NAMESPACE ulc:: DESTINATION ${ULC_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ulcConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ulcConfig.cmake
  INSTALL_DESTINATION ${ULC_INSTALL_CMAKEDIR}
  PATH_VARS ULC_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ulcConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ulcConfig.cmake ${PROJECT_BINARY_DIR}/ulcConfigVersion.cmake
        DESTINATION ${ULC_INSTALL_CMAKEDIR})
