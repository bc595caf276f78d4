# ulc_decode: candump log -> decoded lines (text or JSON). The work is in a library so the
# tests and the benchmark drive exactly what the program runs.
add_library(ulc_decode_lib STATIC decode_log.cpp dbc.cpp field_tables.cpp)
ulc_project_options(ulc_decode_lib)
target_link_libraries(ulc_decode_lib PUBLIC ulc::dbw ulc::can_io)

add_executable(ulc_decode main.cpp)
ulc_project_options(ulc_decode)
target_link_libraries(ulc_decode PRIVATE ulc_decode_lib ulc_app_common CLI11::CLI11)
ulc_install_program(ulc_decode)
# Linked statically (static-pie: ASLR kept) where the toolchain can and no sanitizer or coverage
# runtime needs the dynamic linker: a short log's run is then not mostly the dynamic linker
# relocating libstdc++ (1.7 M of the 2.7 M instructions of a one-line log, docs/performance.md).
include(CheckLinkerFlag)
check_linker_flag(CXX -static-pie ULC_HAVE_STATIC_PIE)
if(ULC_HAVE_STATIC_PIE AND NOT "${CMAKE_CXX_FLAGS} ${CMAKE_EXE_LINKER_FLAGS}" MATCHES "-fsanitize|--coverage")
  target_link_options(ulc_decode PRIVATE -static-pie)
endif()
# The program is build/<preset>/apps/ulc_decode, as scripts/demo.sh runs it.
set_target_properties(ulc_decode PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/apps)
