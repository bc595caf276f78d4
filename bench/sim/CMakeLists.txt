# Speed of the virtual Pacifica: how much faster than real time it runs.
add_executable(bench_sim bench_sim.cpp)
ulc_project_options(bench_sim)
target_link_libraries(bench_sim PRIVATE ulc::sim benchmark::benchmark)
target_compile_definitions(bench_sim PRIVATE ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
