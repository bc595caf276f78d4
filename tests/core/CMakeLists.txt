# Unit tests per part, the controller's rules, and a closed loop against tests/core/plant.hpp.
ulc_add_test(NAME test_core
  SOURCES test_limits.cpp test_speed_reference.cpp test_parts.cpp test_controller.cpp test_accel_limiter.cpp
    test_closed_loop.cpp test_output_guard.cpp test_names.cpp test_load_estimator.cpp
  LIBS ulc::core LABELS core)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): each defines the anonymous-namespace
# constant kDt that test_speed_reference.cpp defines too.
set_source_files_properties(test_parts.cpp test_accel_limiter.cpp test_load_estimator.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
ulc_add_test(NAME test_core_properties SOURCES test_properties.cpp LIBS ulc::core LABELS core)
# Its own executable: it replaces the global operator new and delete.
ulc_add_test(NAME test_core_no_alloc SOURCES test_no_alloc.cpp LIBS ulc::core LABELS core)
