file(GLOB DYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(dynamics ${DYN_SOURCES})
target_link_libraries(dynamics PUBLIC core PRIVATE PkgConfig::BULLET mujoco::mujoco)
add_subdirectory(bench)
