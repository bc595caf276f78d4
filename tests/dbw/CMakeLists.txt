# Protocol library tests: spec examples, codec rules, license assembly, descriptors, signal list.
ulc_add_test(NAME test_dbw_codec
  SOURCES test_codec_spec_examples.cpp test_codec_rules.cpp test_license_assembler.cpp test_descriptors.cpp
          test_signals.cpp
  LIBS ulc::dbw
  LABELS dbw)

# Cross-check against cantools on the shipped DBC. python3 is looked up on PATH when the test
# runs (scripts/test.sh puts .venv/bin first); the script falls back to the repository's .venv
# and fails, never skips, when cantools cannot be imported.
add_executable(dbw_dump dbw_dump.cpp)
ulc_project_options(dbw_dump)
target_link_libraries(dbw_dump PRIVATE ulc::dbw)
add_test(NAME dbw.dbc_cross_check
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/dbc_cross_check.py
          --dump $<TARGET_FILE:dbw_dump>
          --dbc ${PROJECT_SOURCE_DIR}/ulc/dbw/pacifica_dbw.dbc
          --frames 10000)
set_tests_properties(dbw.dbc_cross_check PROPERTIES LABELS "dbw;python" TIMEOUT 600)
