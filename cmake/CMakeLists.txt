# The CMake package of an installed graspsim (docs/design.md section 17): find_package(graspsim)
# gives graspsim::core, quasistatic, dynamics, render, experiment, report, corpus and objects.
include(CMakePackageConfigHelpers)
install(EXPORT graspsimTargets NAMESPACE graspsim:: DESTINATION ${GRASPSIM_CMAKE_INSTALL_DIR})
configure_package_config_file(graspsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake
  INSTALL_DESTINATION ${GRASPSIM_CMAKE_INSTALL_DIR}
  PATH_VARS GRASPSIM_INCLUDE_INSTALL_DIR GRASPSIM_SCENES_INSTALL_DIR)
# 0.x: a consumer built against 0.1 needs 0.1.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/graspsimConfigVersion.cmake
  DESTINATION ${GRASPSIM_CMAKE_INSTALL_DIR})
