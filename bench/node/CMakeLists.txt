# One full node cycle at full bus load, and a 60 s load run of the node loop on a full bus.
find_package(Threads REQUIRED)
add_executable(bench_node bench_node.cpp)
ulc_project_options(bench_node)
ulc_lcm_target(bench_node)
target_link_libraries(bench_node PRIVATE ulc_node_lib benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_node PRIVATE ULC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
