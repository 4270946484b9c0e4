# The engine-neutral protocol here, each engine's adapter in its own folder (bullet/, mujoco/).
file(GLOB DYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/bullet/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/*.cc)
add_library(dynamics ${DYN_SOURCES})
target_link_libraries(dynamics PUBLIC core PRIVATE PkgConfig::BULLET mujoco::mujoco)
# The engine adapters' headers (bullet/, mujoco/) are the simulator's own and are not installed
# (docs/design.md section 2): only this folder's headers are, none of which includes an engine's.
graspsim_install_library(dynamics)
add_subdirectory(bench)
