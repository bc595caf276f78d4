ulc_add_test(NAME test_can_io
  SOURCES
    test_frame_check.cpp
    test_candump.cpp
    test_can_error.cpp
    test_id_filter.cpp
    test_virtual_bus.cpp
    test_socketcan.cpp
    test_replay.cpp
    test_transport.cpp
  LIBS ulc::can_io
  LABELS can_io)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): its anonymous-namespace
# data_frame() and drain() are defined by another source of test_can_io too.
set_source_files_properties(test_socketcan.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
