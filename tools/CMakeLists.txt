# Each tools/<name>.cpp with a main() is one CLI; tools/lib/*.cc is the pipeline library they share.
file(GLOB TOOLS_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cc)
if(TOOLS_LIB_SOURCES)
  add_library(tools_lib ${TOOLS_LIB_SOURCES})
  # The source tree's scenes/ is one place the CLIs look for the shipped scenes.
  target_compile_definitions(tools_lib PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
  target_link_libraries(tools_lib PUBLIC core quasistatic dynamics render
    TBB::tbb nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
else()
  add_library(tools_lib INTERFACE)
  target_link_libraries(tools_lib INTERFACE core quasistatic dynamics render
    TBB::tbb nlohmann_json::nlohmann_json CLI11::CLI11 Threads::Threads)
endif()

# Executable targets are <name>_cli where <name> is also a library (render); the files keep <name>.
foreach(tool simulate render make_objects sweep bench_quasistatic bench_decomposition compare_results bench_surface_distance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    set(target ${tool})
    if(TARGET ${tool})
      set(target ${tool}_cli)
    endif()
    add_executable(${target} ${tool}.cpp)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${tool})
    target_link_libraries(${target} PRIVATE tools_lib)
  endif()
endforeach()

# `cmake --install`: the CLIs in bin/, the shipped scenes in share/graspsim/scenes (where the CLIs
# look for them relative to their own folder; see FindScenesDir in tools/lib/cli.h).
# tools_lib itself is linked into the CLIs and the Python module and is not installed.
install(TARGETS simulate sweep render_cli make_objects compare_results RUNTIME DESTINATION bin)
install(DIRECTORY ${GRASPSIM_SOURCE_DIR}/scenes/ DESTINATION ${GRASPSIM_SCENES_INSTALL_DIR})
