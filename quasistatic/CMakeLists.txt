file(GLOB QS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(quasistatic ${QS_SOURCES})
target_link_libraries(quasistatic
  PUBLIC core
  PRIVATE PkgConfig::IPOPT Qhull::qhullcpp Qhull::qhull_r nlohmann_json::nlohmann_json)
