ulc_add_test(NAME test_scenario SOURCES test_load.cpp test_player.cpp test_score.cpp LIBS ulc::scenario LABELS scenario)
