# bench_core: one Controller::step() (Google Benchmark; not part of the test run), linked with
# the core link-time optimised (ulc/core/CMakeLists.txt) as ulc_node and the scenario runner are.
add_executable(bench_core bench_core.cpp)
ulc_project_options(bench_core)
ulc_link_core_lto(bench_core)
target_link_libraries(bench_core PRIVATE ulc::core benchmark::benchmark)
target_compile_definitions(bench_core PRIVATE ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
