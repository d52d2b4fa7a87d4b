# libFuzzer targets (clang only): configured with -DISPHBS_BUILD_FUZZERS=ON
# (`cmake --preset fuzz`), which instruments the whole build for coverage and runs it under
# AddressSanitizer + UBSan. tests/fuzz/run_fuzzer.sh runs a target on the shipped cases;
# `ctest -L fuzz` in that build runs it for a minute.
add_executable(fuzz_case fuzz_case.cpp)
target_link_libraries(fuzz_case PRIVATE isphbs_coupling)
target_compile_definitions(fuzz_case PRIVATE ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_options(fuzz_case PRIVATE -fsanitize=fuzzer)

add_test(NAME fuzz_case_short
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_case> 60
                 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_case_short)
set_tests_properties(fuzz_case_short PROPERTIES LABELS fuzz TIMEOUT 300)
