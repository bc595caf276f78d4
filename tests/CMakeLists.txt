add_subdirectory(params)
add_subdirectory(dbw)
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(can_io)
add_subdirectory(apps)
add_subdirectory(scenario)
add_subdirectory(baseline)
add_subdirectory(bridge)
add_subdirectory(client)

# The installed package as a consumer sees it: install, find_package(ulc) examples, a
# FetchContent consumer with yaml-cpp alone (scripts/test_install.sh). Not under sanitizers:
# the consumers would need the same flags to link the instrumented libraries.
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  add_test(NAME install.consumers
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install.consumers PROPERTIES LABELS "install" TIMEOUT 600)
endif()
