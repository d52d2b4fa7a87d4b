# Regression tests: each runs a shipped case through the `isphbs` executable, as a user
# would, and checks its summary.json against the case's analytic or measured reference.
add_executable(regression_cases test_cases.cpp)
target_link_libraries(regression_cases PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(regression_cases PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_cases isphbs)
gtest_discover_tests(regression_cases PROPERTIES LABELS regression TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
