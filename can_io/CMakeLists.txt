# ulc::can_io: frames on real buses — candump logs, the in-process virtual bus, SocketCAN.
# Knows nothing of what a frame means (that is ulc::dbw's business).
find_package(Threads REQUIRED)

add_library(ulc_can_io
  frame_check.cpp
  candump.cpp
  can_error.cpp
  id_filter.cpp
  transport.cpp
  virtual_bus.cpp
  socketcan.cpp
  replay.cpp)
add_library(ulc::can_io ALIAS ulc_can_io)
ulc_project_options(ulc_can_io)
target_link_libraries(ulc_can_io PUBLIC ulc::common Threads::Threads)
ulc_install_library(ulc_can_io can_io PC_REQUIRES "ulc-common" PC_LIBS "-pthread")
