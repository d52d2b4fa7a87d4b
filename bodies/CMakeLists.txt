# Body models behind the coupling/body_model.h interface; the only place Bullet is included.
file(GLOB ISPHBS_BODIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(isphbs_bodies ${ISPHBS_BODIES_SOURCES})
add_library(isphbs::bodies ALIAS isphbs_bodies)
target_include_directories(isphbs_bodies PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(isphbs_bodies PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET)
