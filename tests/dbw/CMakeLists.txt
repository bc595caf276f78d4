# Protocol library tests: spec examples, codec rules, license assembly, descriptors, signal list.
ulc_add_test(NAME test_dbw_codec
  SOURCES test_codec_spec_examples.cpp test_codec_rules.cpp test_license_assembler.cpp test_descriptors.cpp
          test_signals.cpp test_codec_every_field.cpp test_codec_flags.cpp
  LIBS ulc::dbw
  LABELS dbw)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): its anonymous-namespace kNaN is
# defined by another source of test_dbw_codec too.
set_source_files_properties(test_codec_every_field.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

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
          --frames 10000
          --ulc-decode $<TARGET_FILE:ulc_decode>
          --log ${PROJECT_SOURCE_DIR}/tests/data/sample_drive.log)
set_tests_properties(dbw.dbc_cross_check PROPERTIES LABELS "dbw;python" TIMEOUT 600 COST 30)

# The generator of tests/data/sample_drive.log (the demo's input); a test checks that the
# committed log is exactly what it writes.
add_executable(make_sample_drive make_sample_drive.cpp)
ulc_project_options(make_sample_drive)
target_link_libraries(make_sample_drive PRIVATE ulc::dbw ulc::can_io)

# ulc_decode as a user runs it: golden text and JSON output, stdin, malformed lines, unknown
# ids, exit codes, and the sample log being exactly the generator's output.
add_test(NAME dbw.ulc_decode_cli
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/ulc_decode_cli_test.py
          --ulc-decode $<TARGET_FILE:ulc_decode>
          --make-sample $<TARGET_FILE:make_sample_drive>
          --source-dir ${PROJECT_SOURCE_DIR})
set_tests_properties(dbw.ulc_decode_cli PROPERTIES LABELS "dbw;python" TIMEOUT 120)

# ulc_decode's number printing against std::to_chars.
ulc_add_test(NAME test_decode_format
  SOURCES test_decode_format.cpp
  LIBS ulc_decode_lib
  LABELS dbw)
