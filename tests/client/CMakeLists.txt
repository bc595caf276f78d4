ulc_add_test(NAME test_client SOURCES test_client.cpp LIBS ulc::client LABELS client)
