ulc_add_test(NAME test_sim
  SOURCES test_load_sim.cpp test_plant.cpp test_modules.cpp test_watchdog.cpp test_reports.cpp test_faults.cpp
  LIBS ulc::sim LABELS sim)
