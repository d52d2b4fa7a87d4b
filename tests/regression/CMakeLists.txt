# Regression tests: each runs a shipped case through the `isphbs` executable, as a user
# would, and checks its summary.json against the case's analytic or measured reference.
add_executable(regression_cases test_cases.cpp)
target_link_libraries(regression_cases PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(regression_cases PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(regression_cases PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_cases isphbs)
gtest_discover_tests(regression_cases PROPERTIES LABELS regression TIMEOUT 900 ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)

# The coupled suite (issue #3): coupled cases against the bodies.csv stored in
# cases/<name>/reference/, the 1-vs-2-thread check, the prescribed-table swap test and bad
# coupled input. `cmake --build <dir> --target bless` (or tests/regression/bless.sh <dir>)
# re-runs the cases and rewrites their stored references, printing what changed.
add_executable(regression_coupled test_coupled.cpp test_floating.cpp)
target_link_libraries(regression_coupled PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(regression_coupled PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(regression_coupled PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_coupled isphbs)
gtest_discover_tests(regression_coupled PROPERTIES LABELS regression TIMEOUT 300
                     ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
add_custom_target(bless
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bless.sh ${CMAKE_BINARY_DIR}
  DEPENDS regression_coupled isphbs USES_TERMINAL
  COMMENT "Re-running the coupled regression cases and rewriting their stored references")

# Issue #4's moorings, joints and bad input: lines against the elastic catenary, locked
# pontoons against the single box they form, bad moorings/joints/waves through the CLI.
add_executable(regression_moorings test_moorings_joints.cpp)
target_link_libraries(regression_moorings PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(regression_moorings PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(regression_moorings PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_moorings isphbs)
gtest_discover_tests(regression_moorings PROPERTIES LABELS regression TIMEOUT 600
                     ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)

# Checkpoint and restart (issue #6): runs killed with SIGKILL and restarted against the same
# runs uninterrupted, byte for byte. Random-moment kills: tests/restart/kill_restart.py.
add_executable(regression_restart test_restart.cpp)
target_link_libraries(regression_restart PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json ${HDF5_LIBRARIES})
target_include_directories(regression_restart PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(regression_restart SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(regression_restart PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_restart isphbs)
# Two of its tests compare against one uninterrupted run in one run directory, made by
# whichever comes first: ctest runs each test in its own process, so run them one at a time.
gtest_discover_tests(regression_restart PROPERTIES LABELS regression TIMEOUT 300
                     ENVIRONMENT OMP_WAIT_POLICY=passive RESOURCE_LOCK restart_runs DISCOVERY_TIMEOUT 60)

# Runs that blow up on purpose (issue #6): exit code 1, status, readable particles.h5.
add_executable(regression_blow_up test_blow_up.cpp)
target_link_libraries(regression_blow_up PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json ${HDF5_LIBRARIES})
target_include_directories(regression_blow_up PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(regression_blow_up SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(regression_blow_up PRIVATE
  ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>"
  ISPHBS_RUN_DIR="${CMAKE_CURRENT_BINARY_DIR}/runs")
add_dependencies(regression_blow_up isphbs)
gtest_discover_tests(regression_blow_up PROPERTIES LABELS regression TIMEOUT 300
                     ENVIRONMENT OMP_WAIT_POLICY=passive DISCOVERY_TIMEOUT 60)
