# install.consumer: `cmake --install` of the build into a prefix of its own, then
#   - the installed tree: libraries, public headers (each one's includes installed too; no
#     adapter or internal header, none including an engine's), the package config, the tools,
#     the scenes, the Python module;
#   - an outside project (tests/install/consumer) configured with find_package(graspsim) against
#     the prefix, built (main.cc only) and run: the installed mug's candidate 12 is stable;
#   - the installed simulate finds the installed scenes (--help, --check, a quasistatic-only run);
#   - PYTHONPATH=<prefix>/<python dir> python3 imports graspsim from the prefix.
# Run by ctest as cmake -P with BINARY_DIR, SOURCE_DIR, WORK_DIR, LIBDIR, GENERATOR, CXX,
# LAUNCHER, PYTHON (empty: no Python module in this build), PYTHON_DIR.
cmake_minimum_required(VERSION 3.22)

function(run what)
  cmake_parse_arguments(ARG "" "WORKING_DIRECTORY;OUTPUT" "COMMAND" ${ARGN})
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${WORK_DIR})
  endif()
  execute_process(COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${what}: ok")
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}${err}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_in text needle what)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: '${needle}' not in:\n${text}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run("cmake --install" COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})

# The installed tree.
set(include ${prefix}/include/graspsim)
foreach(f ${LIBDIR}/libcore.a ${LIBDIR}/libquasistatic.a ${LIBDIR}/libdynamics.a ${LIBDIR}/librender.a
          ${LIBDIR}/cmake/graspsim/graspsimConfig.cmake ${LIBDIR}/cmake/graspsim/graspsimConfigVersion.cmake
          ${LIBDIR}/cmake/graspsim/graspsimTargets.cmake
          include/graspsim/core/scene.h include/graspsim/quasistatic/grasp_analysis.h
          include/graspsim/dynamics/dynamic_grasp.h include/graspsim/render/renderer.h
          bin/simulate bin/sweep bin/render bin/make_objects bin/compare_results
          share/graspsim/scenes/mug.yaml share/graspsim/scenes/hands/sdm.urdf share/graspsim/scenes/objects/mug.obj)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
foreach(f core/internal core/yaml_reader.h dynamics/bullet dynamics/mujoco quasistatic/ipopt_qp.h quasistatic/ipopt_ma27.h)
  if(EXISTS ${include}/${f})
    message(FATAL_ERROR "an internal header is installed: ${include}/${f}")
  endif()
endforeach()
file(GLOB_RECURSE headers RELATIVE ${include} ${include}/*.h)
list(LENGTH headers n)
foreach(h IN LISTS headers)
  file(STRINGS ${include}/${h} engine_includes REGEX "^#include <(btBullet|Bullet|LinearMath|mujoco/)")
  if(engine_includes)
    message(FATAL_ERROR "${h} includes an engine's header: ${engine_includes}")
  endif()
  file(STRINGS ${include}/${h} lines REGEX "^#include \"")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" included "${line}")
    if(NOT EXISTS ${include}/${included})
      message(FATAL_ERROR "${h} includes ${included}, which is not installed")
    endif()
  endforeach()
endforeach()
message(STATUS "${n} public headers, each one's includes installed, none an engine's")

# An outside project against the installed package.
set(consumer_args -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX})
if(LAUNCHER)
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run("consumer: configure" COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/consumer -B ${WORK_DIR}/consumer
    -G ${GENERATOR} ${consumer_args})
run("consumer: build" COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
run("consumer: run" COMMAND ${WORK_DIR}/consumer/consumer OUTPUT out)
message(STATUS "  ${out}")
expect_in("${out}" "${prefix}/share/graspsim/scenes/mug.yaml: 340 candidates; candidate 12: stable" "consumer")
# Held by both engines (the default dynamics.engine both): one of the eight is held by Bullet alone.
expect_in("${out}" "run: 40 candidates, 8 stable, top 8, 7 held" "consumer: RunScene")

# The installed tools find the installed scenes from any folder.
run("simulate --help" COMMAND ${prefix}/bin/simulate --help OUTPUT out)
expect_in("${out}" "--scenes-dir" "simulate --help")
run("simulate --check" COMMAND ${CMAKE_COMMAND} -E env --unset=GRASPSIM_SCENES ${prefix}/bin/simulate --check OUTPUT out)
expect_in("${out}" "${prefix}/share/graspsim/scenes/mug.yaml" "simulate --check")
run("simulate, quasistatic only" COMMAND ${CMAKE_COMMAND} -E env --unset=GRASPSIM_SCENES ${prefix}/bin/simulate
    --limit 4 --no-dynamics --no-render --quiet --out ${WORK_DIR}/out OUTPUT out)
expect_in("${out}" "mug: 4 candidates analysed (340 generated)" "simulate")
if(NOT EXISTS ${WORK_DIR}/out/mug/results.json)
  message(FATAL_ERROR "simulate wrote no ${WORK_DIR}/out/mug/results.json")
endif()

# The installed Python module, from the prefix alone.
if(PYTHON)
  file(WRITE ${WORK_DIR}/import_test.py "import os\nimport graspsim\n\
assert graspsim.__file__.startswith('${prefix}/'), graspsim.__file__\n\
scene = graspsim.load_scene('${prefix}/share/graspsim/scenes/mug.yaml')\n\
print(os.path.relpath(graspsim.__file__, '${prefix}'), graspsim.analyze(scene, 12).outcome)\n")
  run("python3: import graspsim" COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR}
      PYTHONDONTWRITEBYTECODE=1 ${PYTHON} ${WORK_DIR}/import_test.py OUTPUT out)
  message(STATUS "  ${out}")
  expect_in("${out}" "${PYTHON_DIR}/graspsim." "python")
  expect_in("${out}" " stable" "python")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
