ulc_add_test(NAME test_params SOURCES test_load_vehicle.cpp test_load_controller.cpp test_yaml_fields.cpp
  LIBS ulc::params LABELS params)
# Not in the executable's unity build (ULC_UNITY_BUILD_TESTS): its anonymous-namespace error_of()
# is defined by test_load_vehicle.cpp too.
set_source_files_properties(test_load_controller.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
