# Speed of ulc::dbw's encoders and decoders and of ulc_decode's decode loop (not run by ctest).
add_executable(bench_dbw bench_dbw.cpp)
ulc_project_options(bench_dbw)
target_link_libraries(bench_dbw PRIVATE ulc::dbw ulc_decode_lib benchmark::benchmark)
target_compile_definitions(bench_dbw PRIVATE ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
