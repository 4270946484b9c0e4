# Each tools/<name>.cpp with a main() is one CLI, a thin main over the libraries; tools/cli.cc holds
# what they share (CLI11 flags, the shipped scenes, exit codes).
add_library(tools_cli STATIC cli.cc pose_flags.cc)
# The source tree's scenes/ is one place the CLIs look for the shipped scenes.
target_compile_definitions(tools_cli PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
target_link_libraries(tools_cli PUBLIC core corpus report experiment objects CLI11::CLI11 TBB::tbb
  nlohmann_json::nlohmann_json Threads::Threads)

# Executable targets are <name>_cli where <name> is also a library (render); the files keep <name>.
foreach(tool simulate render make_objects sweep bench_fidelity bench_quasistatic bench_quasidynamic bench_decomposition compare_results bench_surface_distance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}.cpp)
    set(target ${tool})
    if(TARGET ${tool})
      set(target ${tool}_cli)
    endif()
    add_executable(${target} ${tool}.cpp)
    set_target_properties(${target} PROPERTIES OUTPUT_NAME ${tool})
    target_link_libraries(${target} PRIVATE tools_cli)
  endif()
endforeach()

# `cmake --install`: the CLIs in bin/, the shipped scenes in share/graspsim/scenes (where the CLIs
# look for them relative to their own folder; see FindScenesDir in tools/cli.h).
# tools_cli is linked into the CLIs only and is not installed.
install(TARGETS simulate sweep render_cli make_objects compare_results RUNTIME DESTINATION bin)
install(DIRECTORY ${GRASPSIM_SOURCE_DIR}/scenes/ DESTINATION ${GRASPSIM_SCENES_INSTALL_DIR})
