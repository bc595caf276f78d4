# Project-wide target helpers. Warnings are errors on the project's own targets only;
# third-party headers come in as SYSTEM includes and never fail the build.

function(ulc_project_options target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
    -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
    -Wimplicit-fallthrough -Werror)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
endfunction()

# A gtest executable whose tests ctest discovers one by one. Its ::testing::TempDir() is a
# directory of its own in the build tree (TEST_TMPDIR), so two builds' test runs at once (dev and
# coverage, or two checkouts) never share a temporary file.
# Usage: ulc_add_test(NAME test_name SOURCES a.cpp b.cpp LIBS ulc::dbw [LABELS x])
function(ulc_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  ulc_project_options(${T_NAME})
  set_target_properties(${T_NAME} PROPERTIES UNITY_BUILD ${ULC_UNITY_BUILD_TESTS})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${T_NAME} PRIVATE
    ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ULC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(tmp "${PROJECT_BINARY_DIR}/test_tmp/${T_NAME}")
  file(MAKE_DIRECTORY "${tmp}")
  gtest_discover_tests(${T_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "TEST_TMPDIR=${tmp}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# LCM callbacks trip UBSan's vptr check (LCM 1.3.1 calls handlers through void*);
# disable that single check on targets that use LCM, nothing else.
function(ulc_lcm_target target)
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
    target_compile_options(${target} PRIVATE -fno-sanitize=vptr)
    target_link_options(${target} PRIVATE -fno-sanitize=vptr)
  endif()
  target_link_libraries(${target} PRIVATE PkgConfig::LCM)
endfunction()

# A library that `cmake --install` puts in place: exported as ulc::<name> in ulcTargets.cmake
# (find_package(ulc)), with a pkg-config file ulc-<name>.pc.
# Usage: ulc_install_library(ulc_core core [PC_REQUIRES "ulc-dbw ulc-params"] [PC_LIBS "-pthread"])
function(ulc_install_library target name)
  cmake_parse_arguments(L "" "PC_REQUIRES;PC_LIBS" "" ${ARGN})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  install(TARGETS ${target} EXPORT ulcTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  get_target_property(type ${target} TYPE)
  # prefix relative to the .pc file, so the files stay right wherever the tree is installed
  # (cmake --install --prefix DIR, DESTDIR, a moved tree).
  file(RELATIVE_PATH ULC_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
  string(REGEX REPLACE "/$" "" ULC_PC_TO_PREFIX "${ULC_PC_TO_PREFIX}")
  set(ULC_PC_NAME ulc-${name})
  set(ULC_PC_REQUIRES "${L_PC_REQUIRES}")
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(ULC_PC_LIBS "")
  else()
    set(ULC_PC_LIBS "-L\${libdir} -l${target} ${L_PC_LIBS}")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/ulc.pc.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/ulc-${name}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/ulc-${name}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  set_property(GLOBAL APPEND PROPERTY ULC_INSTALLED_LIBRARIES ulc::${name})
endfunction()

# A program that `cmake --install` puts in bin/.
function(ulc_install_program target)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
