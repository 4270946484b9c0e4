# The run's outputs: results.json (write, read, compare), report.html, fidelity.md, pictures of
# grasps, tables, charts, sweep heatmaps and the scene check.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(report ${REPORT_SOURCES})
target_link_libraries(report PUBLIC experiment render PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(report PRIVATE GRASPSIM_THREE_JS_DIR="${THREE_JS_DIR}" GRASPSIM_CHART_JS_DIR="${CHART_JS_DIR}")
graspsim_install_library(report)
