# Google Benchmark programs, one directory per part. Not part of the test run.
add_subdirectory(can_io)
add_subdirectory(dbw)
add_subdirectory(sim)
add_subdirectory(core)
add_subdirectory(node)
add_subdirectory(scenario)
