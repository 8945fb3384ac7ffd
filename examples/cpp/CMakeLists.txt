# An external project that uses an installed manikin:
#   cmake -S examples/cpp -B build/consumer -DCMAKE_PREFIX_PATH=<manikin install prefix>
cmake_minimum_required(VERSION 3.18...4.5)
project(manikin_consumer LANGUAGES CXX)
find_package(manikin 0.1 REQUIRED)
add_executable(scaled_arm scaled_arm.cpp)
target_link_libraries(scaled_arm PRIVATE manikin::manikin)
target_compile_definitions(scaled_arm PRIVATE MANIKIN_TABLE_DIR="${manikin_DATA_DIR}/anthropometry")
add_executable(default_posture default_posture.cpp)
target_link_libraries(default_posture PRIVATE manikin::manikin)
