# The `ulc` Python package (docs/python.md): the pybind11 extension ulc._ulc built from the
# project's libraries, next to the package's pure-Python files, in build/<preset>/python/ulc/.
# scripts/test.sh points the venv at build/<preset>/python with a .pth file; ctest runs pytest
# with PYTHONPATH set to it. `cmake --install` puts the package in <prefix>/share/ulc/python/ulc/
# (next to the LCM types' ulc_lcm/), where it finds the installed params/; the sweep example runs
# against that install in the ctest test install.consumers (scripts/test_install.sh).

# A sanitizer build's module could only load into a Python started with the sanitizer runtimes
# preloaded; the package is built and tested in the plain presets (dev, release) only.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  message(STATUS "ulc Python package: skipped in a sanitizer build (built and tested in dev and release)")
  return()
endif()

# The interpreter the extension is built for is the project's venv (scripts/setup.sh): it has
# numpy, dask and pytest. ULC_VENV overrides its place, as in scripts/setup.sh.
if(NOT DEFINED Python3_EXECUTABLE)
  if(DEFINED ENV{ULC_VENV})
    set(Python3_EXECUTABLE "$ENV{ULC_VENV}/bin/python")
  elseif(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(Python3_EXECUTABLE "${PROJECT_SOURCE_DIR}/.venv/bin/python")
  endif()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# The closed-loop runner is the library target of apps/ulc_scenarios.
if(NOT TARGET ulc_scenario_runner)
  message(FATAL_ERROR "ULC_BUILD_PYTHON needs the scenario runner target ulc_scenario_runner "
                      "(apps/ulc_scenarios)")
endif()

set(ULC_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR})

pybind11_add_module(ulc_python MODULE
  src/module.cpp
  src/dbw_bindings.cpp
  src/core_bindings.cpp
  src/sim_bindings.cpp
  src/run_bindings.cpp
  src/params_bindings.cpp)
ulc_project_options(ulc_python)
# GCC 12 at -O2 reports -Wnull-dereference inside pybind11's and libstdc++'s templates as the
# bindings instantiate them (false positives in third-party code the module cannot change); the
# project's own libraries keep the warning as an error.
target_compile_options(ulc_python PRIVATE -Wno-null-dereference)
set_target_properties(ulc_python PROPERTIES UNITY_BUILD ${ULC_UNITY_BUILD_TESTS})
target_link_libraries(ulc_python PRIVATE ${CMAKE_DL_LIBS}
  ulc_scenario_runner ulc::baseline ulc::scenario ulc::scenario_sim ulc::bridge ulc::core ulc::sim
  ulc::params ulc::dbw)
target_compile_definitions(ulc_python PRIVATE ULC_PARAMS_DIR="${PROJECT_SOURCE_DIR}/params")
set_target_properties(ulc_python PROPERTIES
  OUTPUT_NAME _ulc
  LIBRARY_OUTPUT_DIRECTORY ${ULC_PYTHON_DIR}/ulc)

# The extension links the project's static libraries into a shared object.
foreach(lib ulc_scenario_runner ulc_baseline ulc_scenario ulc_scenario_sim ulc_bridge ulc_core
            ulc_sim ulc_params ulc_dbw ulc_common)
  if(TARGET ${lib})
    get_target_property(type ${lib} TYPE)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
    endif()
  endif()
endforeach()

# The package's Python files, copied next to the extension (configure_file re-copies on change).
file(GLOB ULC_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ulc/*.py)
foreach(f ${ULC_PY_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${ULC_PYTHON_DIR}/ulc/${name} COPYONLY)
endforeach()

# The interpreter the module is built for, for scripts/test_install.sh (the installed sweep).
file(GENERATE OUTPUT ${ULC_PYTHON_DIR}/interpreter.txt CONTENT "${Python3_EXECUTABLE}\n")

install(TARGETS ulc_python LIBRARY DESTINATION ${CMAKE_INSTALL_DATADIR}/ulc/python/ulc)
install(FILES ${ULC_PY_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/ulc/python/ulc)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/examples/python_sweep.py
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

if(ULC_BUILD_TESTS)
  set(env "PYTHONPATH=${ULC_PYTHON_DIR}" "ULC_PARAMS_DIR=${PROJECT_SOURCE_DIR}/params")
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_pytest PROPERTIES
                       ENVIRONMENT "${env}" LABELS python TIMEOUT 300)
endif()
