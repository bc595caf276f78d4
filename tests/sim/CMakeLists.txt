ulc_add_test(NAME test_sim
  SOURCES test_load_sim.cpp test_plant.cpp test_modules.cpp test_watchdog.cpp test_reports.cpp
          test_faults.cpp test_properties.cpp
  LIBS ulc::sim LABELS sim)

# Replaces the global operator new to count allocations, so it lives in its own executable.
ulc_add_test(NAME test_sim_no_alloc SOURCES test_no_alloc.cpp LIBS ulc::sim LABELS sim)
