# The examples: a separate CMake project that uses an INSTALLED ULC through find_package(ulc).
#
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=<ulc install prefix>
#   cmake --build build/examples
#
# scripts/test_install.sh installs ULC into a temporary prefix, builds these and runs them
# (the ctest test install.consumers). Each file says what it shows.
cmake_minimum_required(VERSION 3.22)
project(ulc_examples LANGUAGES CXX)

find_package(ulc 0.1 REQUIRED COMPONENTS core dbw bridge client sim can_io params)

# decode_log LOG: a candump log into one decoded line per frame (ulc::dbw + ulc::can_io).
add_executable(decode_log decode_log.cpp)
target_link_libraries(decode_log PRIVATE ulc::dbw ulc::can_io)

# link_controller: the controller linked into a stack that fills core::Inputs itself.
add_executable(link_controller link_controller.cpp)
target_link_libraries(link_controller PRIVATE ulc::core)
target_compile_definitions(link_controller PRIVATE ULC_PARAMS_DIR="${ulc_PARAMS_DIR}")

# own_transport: the ULC (controller + bridge) on a CAN driver of your own.
add_executable(own_transport own_transport.cpp)
target_link_libraries(own_transport PRIVATE ulc::bridge ulc::sim)
target_compile_definitions(own_transport PRIVATE ULC_PARAMS_DIR="${ulc_PARAMS_DIR}")

# drive_with_client: an autonomy stack drives over CAN with ulc::client, against a ULC and the
# virtual Pacifica on the in-process virtual bus.
add_executable(drive_with_client drive_with_client.cpp)
target_link_libraries(drive_with_client PRIVATE ulc::client ulc::bridge ulc::sim ulc::can_io)
target_compile_definitions(drive_with_client PRIVATE ULC_PARAMS_DIR="${ulc_PARAMS_DIR}")

# The Python sweep example lives with the Python package (python/; engineer py).

foreach(example decode_log link_controller own_transport drive_with_client)
  target_compile_options(${example} PRIVATE -Wall -Wextra -Werror)
endforeach()
