file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
find_package(Freetype REQUIRED)
add_library(render ${RENDER_SOURCES})
target_link_libraries(render PUBLIC core PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype
  Threads::Threads nlohmann_json::nlohmann_json)
target_include_directories(render PRIVATE ${TINYGLTF_INCLUDE_DIR})
graspsim_install_library(render)

add_subdirectory(bench)
