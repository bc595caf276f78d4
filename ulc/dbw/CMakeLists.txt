# ulc::dbw: the wire protocol. Message structs (messages.hpp), descriptors, pure encode/decode
# (codec.hpp), the license page assembler (license.hpp) and the per-signal view used by
# ulc_decode and the cantools cross-check (signals.hpp). The DBC pacifica_dbw.dbc describes the
# same layouts for other tools.
add_library(ulc_dbw STATIC
  codec.cpp
  license.cpp
  signals.cpp
)
add_library(ulc::dbw ALIAS ulc_dbw)
ulc_project_options(ulc_dbw)
target_link_libraries(ulc_dbw PUBLIC ulc::common)
ulc_install_library(ulc_dbw dbw PC_REQUIRES "ulc-common")
