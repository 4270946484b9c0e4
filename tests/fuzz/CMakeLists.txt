# Loader fuzz targets (docs/design.md section 15), one per loader: fuzz_<t>.cc defines
# LLVMFuzzerTestOneInput; corpus/<t>/ holds its seeds and regression inputs, <t>.dict its tokens.
#  - every build: <t>_replay (the target with replay_main.cc) is a ctest that runs the corpus
#    and a fixed number of deterministic mutations of it;
#  - GRASPSIM_FUZZ=ON (clang): <t> is the libFuzzer binary (bash tools/setup.sh fuzz runs it).
set(FUZZ_TARGETS fuzz_mesh fuzz_scene fuzz_urdf)
set(FUZZ_MUTATIONS 2000)            # per target: a few seconds in Release
set(FUZZ_SANITIZED_MUTATIONS 500)   # under GRASPSIM_SANITIZED=1 (ASan/UBSan), about as long

foreach(target ${FUZZ_TARGETS})
  add_executable(${target}_replay ${target}.cc replay_main.cc)
  target_link_libraries(${target}_replay PRIVATE core)
  target_compile_definitions(${target}_replay PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
  add_test(NAME FuzzReplay.${target}
           COMMAND ${target}_replay --mutations ${FUZZ_MUTATIONS}
                   --sanitized-mutations ${FUZZ_SANITIZED_MUTATIONS}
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
