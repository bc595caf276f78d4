# Unit tests per part, the controller's rules, and a closed loop against tests/core/plant.hpp.
ulc_add_test(NAME test_core
  SOURCES test_limits.cpp test_speed_reference.cpp test_parts.cpp test_controller.cpp
  LIBS ulc::core LABELS core)
