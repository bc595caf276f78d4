ulc_add_test(NAME test_bridge
  SOURCES test_input_assembler.cpp test_output_encoder.cpp
  LIBS ulc::bridge
  LABELS bridge)
