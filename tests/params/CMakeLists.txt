ulc_add_test(NAME test_params SOURCES test_load_vehicle.cpp test_load_controller.cpp test_yaml_fields.cpp
  LIBS ulc::params LABELS params)
