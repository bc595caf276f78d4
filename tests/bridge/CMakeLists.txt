ulc_add_test(NAME test_bridge
  SOURCES test_input_assembler.cpp test_output_encoder.cpp
  LIBS ulc::bridge
  LABELS bridge)
# Issue 10, defect 2: the controller and the encoder against absurd inputs (its own executable:
# a randomized property run of ~10 s in Debug).
ulc_add_test(NAME test_absurd_inputs SOURCES test_absurd_inputs.cpp LIBS ulc::bridge ulc::params LABELS core bridge)
