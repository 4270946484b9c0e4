file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc)
add_library(core ${CORE_SOURCES})
target_include_directories(core PUBLIC $<BUILD_INTERFACE:${GRASPSIM_SOURCE_DIR}>
                                       $<INSTALL_INTERFACE:${GRASPSIM_INCLUDE_INSTALL_DIR}>)
target_link_libraries(core
  PUBLIC Eigen3::Eigen
  PRIVATE yaml-cpp assimp::assimp PkgConfig::URDFDOM PkgConfig::BULLET Coin::Coin PkgConfig::TINYXML fcl ${HACD_LIBRARY})
# internal/ (Bullet and FCL) and the yaml-cpp reader are core's own, never in a public header.
graspsim_install_library(core PRIVATE_HEADERS yaml_reader.h)
