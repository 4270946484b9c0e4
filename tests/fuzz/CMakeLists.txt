# Loader fuzz targets (docs/design.md section 15), one per loader: fuzz_<t>.cc defines
# LLVMFuzzerTestOneInput; corpus/<t>/ holds its seeds and regression inputs, <t>.dict its tokens.
#  - every build: <t>_replay (the target with replay_main.cc) is a ctest that runs the corpus
#    and a fixed number of deterministic mutations of it;
#  - GRASPSIM_FUZZ=ON (clang): <t> is the libFuzzer binary (bash tools/setup.sh fuzz runs it).
set(FUZZ_TARGETS fuzz_mesh fuzz_scene fuzz_urdf fuzz_poses)
set(FUZZ_MUTATIONS 2000)  # per target: under 10 s in Release
# Under GRASPSIM_SANITIZED=1 (ASan, UBSan), under 20 s each: assimp's OBJ reader fills two 16 MB
# buffers per file, slow in a sanitized process.
set(FUZZ_SANITIZED_MUTATIONS_fuzz_mesh 200)
set(FUZZ_SANITIZED_MUTATIONS_fuzz_scene 500)
set(FUZZ_SANITIZED_MUTATIONS_fuzz_urdf 500)
set(FUZZ_SANITIZED_MUTATIONS_fuzz_poses 500)

foreach(target ${FUZZ_TARGETS})
  add_executable(${target}_replay ${target}.cc replay_main.cc)
  target_link_libraries(${target}_replay PRIVATE core)
  target_compile_definitions(${target}_replay PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
  add_test(NAME FuzzReplay.${target}
           COMMAND ${target}_replay --mutations ${FUZZ_MUTATIONS}
                   --sanitized-mutations ${FUZZ_SANITIZED_MUTATIONS_${target}}
                   --dict ${CMAKE_CURRENT_SOURCE_DIR}/${target}.dict
                   --save ${CMAKE_CURRENT_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(FuzzReplay.${target} PROPERTIES TIMEOUT 300)

  if(GRASPSIM_FUZZ)
    add_executable(${target} ${target}.cc)
    target_link_libraries(${target} PRIVATE core)
    target_compile_definitions(${target} PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
