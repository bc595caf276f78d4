ulc_add_test(NAME test_baseline SOURCES test_twist_controller.cpp LIBS ulc::baseline LABELS baseline)
