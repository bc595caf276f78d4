# libFuzzer harnesses (docs/reliability.md, "Fuzzing"). Built by the `fuzz` preset only (clang,
# -fsanitize=fuzzer-no-link,address,undefined on everything; -fsanitize=fuzzer links each
# harness's main). Each harness has a seed corpus in fuzz/corpus/<harness>/.
#   cmake --preset fuzz && cmake --build --preset fuzz
#   build/fuzz/fuzz/fuzz_dbw_codec -max_total_time=10 fuzz/corpus/fuzz_dbw_codec
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ULC_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
endif()

set(ULC_FUZZERS)
function(ulc_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  ulc_project_options(${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(ULC_FUZZERS ${ULC_FUZZERS} ${name} PARENT_SCOPE)
endfunction()

ulc_add_fuzzer(fuzz_dbw_codec ulc::dbw)
ulc_add_fuzzer(fuzz_candump ulc::can_io)
ulc_add_fuzzer(fuzz_load_vehicle ulc::params)
ulc_add_fuzzer(fuzz_load_controller ulc::params)
ulc_add_fuzzer(fuzz_load_sim ulc::params)
ulc_add_fuzzer(fuzz_load_scenario ulc::scenario)
ulc_add_fuzzer(fuzz_controller ulc::core ulc::bridge ulc::params)

# `cmake --build --preset fuzz` builds exactly these (not the programs or the tests).
add_custom_target(fuzzers DEPENDS ${ULC_FUZZERS})
