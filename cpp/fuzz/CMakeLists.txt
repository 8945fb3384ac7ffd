# libFuzzer targets (Clang only); build with the `fuzz` preset, which also turns on ASan+UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MANIKIN_BUILD_FUZZERS needs Clang (libFuzzer): use the fuzz preset (clang++)")
endif()
add_executable(fuzz_anthropometry_csv fuzz_anthropometry_csv.cpp)
target_link_libraries(fuzz_anthropometry_csv PRIVATE manikin::manikin)
target_compile_options(fuzz_anthropometry_csv PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_anthropometry_csv PRIVATE -fsanitize=fuzzer)
