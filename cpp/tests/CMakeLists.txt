find_package(GTest REQUIRED)
add_executable(manikin_tests
  test_segment.cpp
  test_anthropometry.cpp
  test_kinematics.cpp
  test_dynamics.cpp
  test_filter.cpp
  test_worker.cpp
  test_posture.cpp
  test_reach.cpp
  test_parallel.cpp
  test_ergonomics.cpp
  test_default_model.cpp)
target_link_libraries(manikin_tests PRIVATE manikin::manikin GTest::gtest GTest::gtest_main)
target_compile_definitions(manikin_tests PRIVATE
  MANIKIN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/python/manikin/data/anthropometry")
include(GoogleTest)
gtest_discover_tests(manikin_tests DISCOVERY_TIMEOUT 60)
