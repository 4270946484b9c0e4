file(GLOB DYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(dynamics ${DYN_SOURCES})
target_link_libraries(dynamics PUBLIC core PRIVATE PkgConfig::BULLET mujoco::mujoco)
# The engine adapters' headers are the simulator's own (docs/design.md section 2).
graspsim_install_library(dynamics PRIVATE_HEADERS bullet_world.h mujoco_world.h)
add_subdirectory(bench)
