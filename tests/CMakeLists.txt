find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror the source tree: tests/<module>/test_*.cpp, one executable per file.
foreach(module fluid coupling bodies)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${module}_${name} ${src})
    target_link_libraries(${module}_${name} PRIVATE isphbs_coupling GTest::gtest_main)
    target_include_directories(${module}_${name} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
    target_link_libraries(${module}_${name} PRIVATE ${HDF5_LIBRARIES})
    target_compile_definitions(${module}_${name} PRIVATE
      ISPHBS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ISPHBS_BINARY="$<TARGET_FILE:isphbs>")
    add_dependencies(${module}_${name} isphbs)
    # libgomp's default spin-wait makes 2-thread runs crawl when the cores are shared (CI).
    gtest_discover_tests(${module}_${name} PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive
                         DISCOVERY_TIMEOUT 60)
  endforeach()
endforeach()

# Debian's python3 (numpy, yaml): the analysis scripts' tests and the transmission tests.
find_program(ISPHBS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_subdirectory(regression)

# The mutation test (label fuzz): 150 broken variants of the shipped cases through
# `isphbs check`, a few accepted ones run for some steps; none may crash, hang or be refused
# without naming its line or key. The full run (1000 mutants) is in docs/user-guide.md.
if(ISPHBS_PYTHON3)
  add_test(NAME mutation_cases_short
           COMMAND ${ISPHBS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/mutate_cases.py
                   --isphbs $<TARGET_FILE:isphbs> --count 150 --seed 6 --jobs 2 --run-sample 3)
  set_tests_properties(mutation_cases_short PROPERTIES LABELS fuzz TIMEOUT 600)
  # The wave-flume period estimator of cases/wave_flume/analyse_gauges.py (numpy, yaml).
  add_test(NAME analyse_gauges_fitted_period
           COMMAND ${ISPHBS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_fitted_period.py)
  set_tests_properties(analyse_gauges_fitted_period PROPERTIES LABELS unit TIMEOUT 120)
  # The linear potential-flow reference of cases/macagno_fixed_box (numpy).
  add_test(NAME linear_box_transmission_reference
           COMMAND ${ISPHBS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_linear_box_transmission.py)
  set_tests_properties(linear_box_transmission_reference PROPERTIES LABELS unit TIMEOUT 120)
  # The incident/reflected split from snapshots of cases/ren2015_floating_box (numpy, h5py).
  add_test(NAME incident_wave_split
           COMMAND ${ISPHBS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_incident_wave.py)
  set_tests_properties(incident_wave_split PROPERTIES LABELS unit TIMEOUT 120)
  # Two runs of the Ren box compared window by window (analyse_motion.py --against; numpy, yaml).
  add_test(NAME compare_box_motion
           COMMAND ${ISPHBS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_compare_motion.py)
  set_tests_properties(compare_box_motion PROPERTIES LABELS unit TIMEOUT 120)
endif()

if(ISPHBS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
