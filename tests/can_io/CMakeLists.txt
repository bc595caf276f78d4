ulc_add_test(NAME test_can_io
  SOURCES test_frame_check.cpp test_candump.cpp
  LIBS ulc::can_io
  LABELS can_io)
