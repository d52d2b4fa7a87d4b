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

add_subdirectory(regression)

if(ISPHBS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
