ulc_add_test(NAME test_scenario SOURCES test_load.cpp test_player.cpp LIBS ulc::scenario LABELS scenario)
