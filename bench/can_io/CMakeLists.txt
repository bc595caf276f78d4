add_executable(bench_can_io bench_can_io.cpp)
ulc_project_options(bench_can_io)
target_link_libraries(bench_can_io PRIVATE ulc::can_io benchmark::benchmark)
