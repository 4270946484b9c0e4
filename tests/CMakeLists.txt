# One GoogleTest executable per library folder: tests/<folder>/*_test.cc.
foreach(suite core quasistatic dynamics render experiment report tools)
  file(GLOB SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*_test.cc)
  if(SUITE_SOURCES)
    add_executable(${suite}_tests ${SUITE_SOURCES})
    target_link_libraries(${suite}_tests PRIVATE GTest::gtest GTest::gtest_main)
    if(suite STREQUAL "tools")
      target_link_libraries(${suite}_tests PRIVATE tools_cli)
      add_dependencies(${suite}_tests simulate render_cli compare_results make_objects sweep)
    else()
      target_link_libraries(${suite}_tests PRIVATE ${suite})
    endif()
    if(suite STREQUAL "report")  # grasp_gltf_test reads the glTF files back with assimp
      target_link_libraries(${suite}_tests PRIVATE assimp::assimp)
    endif()
    if(suite STREQUAL "dynamics")  # decomposition_drop_test builds its own Bullet world
      target_link_libraries(${suite}_tests PRIVATE PkgConfig::BULLET)
    endif()
    target_compile_definitions(${suite}_tests PRIVATE
      GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}" GRASPSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(${suite}_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..
      DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# The loader fuzz targets: replayed on their corpus in every build, libFuzzer with GRASPSIM_FUZZ.
add_subdirectory(fuzz)

# The Python module's pytest files, one ctest test each (not in sanitizer builds: see the top level).
if(GRASPSIM_PYTHON)
  add_subdirectory(python)
endif()
# The report's 3D view opened in headless Chromium (Debian's chromium; tests/browser/).
add_test(NAME browser.report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser_test.sh ${CMAKE_BINARY_DIR} ${GRASPSIM_SOURCE_DIR})
set_tests_properties(browser.report PROPERTIES TIMEOUT 600)
# `cmake --install` into a folder of its own, then an outside project built against it.
add_subdirectory(install)
# simulate and sweep --slurm against a one-node Slurm the test starts and stops itself
# (tools/local_slurm.sh); skipped (77) only when the Slurm daemons are not installed.
add_test(NAME slurm.corpus
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_corpus_test.sh ${CMAKE_BINARY_DIR} ${GRASPSIM_SOURCE_DIR})
set_tests_properties(slurm.corpus PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# Fault injection (tools/kill_test.sh): simulate killed with SIGKILL at random moments leaves
# every file whole, and the run after the kills equals an uninterrupted one.
add_test(NAME fault.kill_simulate
  COMMAND bash ${GRASPSIM_SOURCE_DIR}/tools/kill_test.sh 4 3 ${CMAKE_BINARY_DIR}/kill_test/out --
          ${CMAKE_BINARY_DIR}/tools/simulate --scene ${GRASPSIM_SOURCE_DIR}/scenes/mug.yaml --limit 80
          --dynamics top --threads 2 --quiet --out ${CMAKE_BINARY_DIR}/kill_test/out)
set_tests_properties(fault.kill_simulate PROPERTIES TIMEOUT 300
  ENVIRONMENT "COMPARE_RESULTS=${CMAKE_BINARY_DIR}/tools/compare_results;PYTHON=${Python3_EXECUTABLE}")
