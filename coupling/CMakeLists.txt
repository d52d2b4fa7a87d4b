# Case file, scene building, the coupled time loop and output; the `isphbs` executable.
file(GLOB ISPHBS_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ISPHBS_COUPLING_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(isphbs_coupling ${ISPHBS_COUPLING_SOURCES})
add_library(isphbs::coupling ALIAS isphbs_coupling)
target_include_directories(isphbs_coupling PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(isphbs_coupling SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(isphbs_coupling PUBLIC ISPHBS_VERSION="${PROJECT_VERSION}")
target_link_libraries(isphbs_coupling
  PUBLIC isphbs_fluid isphbs_bodies yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE ${HDF5_LIBRARIES})

add_executable(isphbs main.cpp)
target_link_libraries(isphbs PRIVATE isphbs_coupling CLI11::CLI11)
