cmake_minimum_required(VERSION 3.22)
project(graspsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRASPSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRASPSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
if(GRASPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
option(GRASPSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, ASan, UBSan)" OFF)
# The sanitizers of the fuzz build: "address,undefined", or "undefined" alone for long campaigns of
# the mesh loader (assimp's OBJ reader allocates and fills 16 MB per file, slow under ASan).
set(GRASPSIM_FUZZ_SANITIZERS "address,undefined" CACHE STRING "Sanitizers of the fuzz build")
if(GRASPSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRASPSIM_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Coverage instrumentation everywhere; the fuzz targets alone link libFuzzer (-fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link,${GRASPSIM_FUZZ_SANITIZERS} -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${GRASPSIM_FUZZ_SANITIZERS})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Every third-party dependency is found here, once; tools/setup.sh lists the Debian packages.
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(Qhull REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(mujoco 2.2 REQUIRED)  # MuJoCo 2.2.2 (libmujoco-dev): the dynamic check's second engine
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
find_package(Coin REQUIRED)  # Coin3D (libcoin-dev): GraspIt!'s Open Inventor and VRML geometry
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # GraspIt!'s body and robot XML
# HACD (Bullet's Extras, no pkg-config file): the build whose library name matches graspsim's
# double-precision Bullet; its headers' Real is double (core/convex_decomposition.cc checks).
find_library(HACD_LIBRARY NAMES HACD-float64 REQUIRED)
# tinygltf (header-only, libtinygltf-dev): the glTF 2.0 writer, inside render/gltf.cc only.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
# three.js r111 (libjs-three): the report's 3D viewer, copied next to report.html (report/).
find_path(THREE_JS_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
# Chart.js 3 (libjs-chart.js): the report's charts, copied next to report.html and sweep.html (report/).
find_path(CHART_JS_DIR chart.min.js PATHS /usr/share/javascript/chart.js NO_DEFAULT_PATH REQUIRED)

# The Python module (python/; Debian's python3-dev, python3-numpy, pybind11-dev). Not built under
# the sanitizers: an ASan runtime cannot be brought into a python3 process by its dlopen of an
# extension module, so neither the module nor its tests exist in those builds.
option(GRASPSIM_BUILD_PYTHON "Build the Python module graspsim (python/)" ON)
set(GRASPSIM_PYTHON OFF)
if(GRASPSIM_BUILD_PYTHON AND NOT GRASPSIM_SANITIZE AND NOT GRASPSIM_FUZZ)
  set(GRASPSIM_PYTHON ON)
  # The first python3 on PATH that imports numpy (Debian's /usr/bin/python3 when an earlier one,
  # such as a pyenv or virtualenv interpreter, has no numpy); -DPython3_EXECUTABLE=... chooses.
  if(NOT Python3_EXECUTABLE)
    string(REPLACE ":" ";" path_dirs "$ENV{PATH}")
    foreach(dir IN LISTS path_dirs)
      if(EXISTS "${dir}/python3" AND NOT Python3_EXECUTABLE)
        execute_process(COMMAND "${dir}/python3" -c "import numpy" RESULT_VARIABLE no_numpy
                        OUTPUT_QUIET ERROR_QUIET)
        if(no_numpy EQUAL 0)
          set(Python3_EXECUTABLE "${dir}/python3" CACHE FILEPATH "The Python of the graspsim module")
        endif()
      endif()
    endforeach()
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.6 CONFIG REQUIRED)  # after Python3: pybind11 then uses FindPython's targets
  # Where `cmake --install` puts the module, relative to the prefix: Debian's layout for its python3
  # (/usr/lib/python3/dist-packages with the prefix /usr; PYTHONPATH=<prefix>/<dir> otherwise).
  set(GRASPSIM_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
      "Install folder of the Python module, relative to the prefix")
endif()

# The installed layout (docs/design.md section 17): libraries in lib/, public headers in
# include/graspsim/<folder>/, the package config in lib/cmake/graspsim/, scenes in share/.
include(GNUInstallDirs)
set(GRASPSIM_INCLUDE_INSTALL_DIR "${CMAKE_INSTALL_INCLUDEDIR}/graspsim")
set(GRASPSIM_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/graspsim")
set(GRASPSIM_SCENES_INSTALL_DIR "share/graspsim/scenes")  # where FindScenesDir (tools/cli.h) looks
include(cmake/GraspsimInstall.cmake)

set(GRASPSIM_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_compile_definitions(GRASPSIM_VERSION="${PROJECT_VERSION}")

add_subdirectory(core)
add_subdirectory(quasistatic)
add_subdirectory(dynamics)
add_subdirectory(render)
add_subdirectory(experiment)
add_subdirectory(report)
add_subdirectory(corpus)
add_subdirectory(objects)
add_subdirectory(tools)
if(GRASPSIM_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(cmake)

if(GRASPSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
