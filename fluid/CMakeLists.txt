# The fluid core: particles, kernels, neighbour search, operators, PPE and the projection
# step. Knows nothing of Bullet or of the case file.
file(GLOB ISPHBS_FLUID_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM ISPHBS_FLUID_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hypre_pressure_solver.cpp)
add_library(isphbs_fluid ${ISPHBS_FLUID_SOURCES})
add_library(isphbs::fluid ALIAS isphbs_fluid)
target_include_directories(isphbs_fluid PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(isphbs_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE isphbs_umfpack)
if(ISPHBS_WITH_HYPRE)
  # BoomerAMG (fluid/hypre_pressure_solver.cpp); MPI only for hypre's single-rank communicator.
  target_sources(isphbs_fluid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/hypre_pressure_solver.cpp)
  target_link_libraries(isphbs_fluid PRIVATE isphbs_hypre)
  target_compile_definitions(isphbs_fluid PUBLIC ISPHBS_HAVE_HYPRE)
endif()
