# The fluid core: particles, kernels, neighbour search, operators, PPE and the projection
# step. Knows nothing of Bullet or of the case file.
file(GLOB ISPHBS_FLUID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(isphbs_fluid ${ISPHBS_FLUID_SOURCES})
add_library(isphbs::fluid ALIAS isphbs_fluid)
target_include_directories(isphbs_fluid PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(isphbs_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE isphbs_umfpack)
