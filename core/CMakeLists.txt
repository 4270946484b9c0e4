file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc)
add_library(core ${CORE_SOURCES})
target_include_directories(core PUBLIC ${GRASPSIM_SOURCE_DIR})
target_link_libraries(core
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp PkgConfig::URDFDOM PkgConfig::BULLET fcl ${HACD_LIBRARY})
