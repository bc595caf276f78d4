# Protocol library tests: spec examples, codec rules, license assembly, descriptors.
ulc_add_test(NAME test_dbw_codec
  SOURCES test_codec_spec_examples.cpp test_codec_rules.cpp test_license_assembler.cpp test_descriptors.cpp
  LIBS ulc::dbw
  LABELS dbw)
