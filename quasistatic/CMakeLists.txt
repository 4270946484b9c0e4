file(GLOB QS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(quasistatic ${QS_SOURCES} ${GRASPSIM_SOURCE_DIR}/core/types.h)
set_target_properties(quasistatic PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(quasistatic
  PUBLIC core
  PRIVATE PkgConfig::IPOPT Qhull::qhullcpp Qhull::qhull_r nlohmann_json::nlohmann_json)
# The Ipopt adapter's headers are the QP's own (docs/design.md section 2).
graspsim_install_library(quasistatic PRIVATE_HEADERS ipopt_qp.h ipopt_ma27.h)
add_subdirectory(bench)
