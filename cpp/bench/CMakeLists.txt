find_package(benchmark REQUIRED)
add_executable(manikin_bench bench_kinematics.cpp)
target_link_libraries(manikin_bench PRIVATE manikin::manikin benchmark::benchmark benchmark::benchmark_main)
