# An outside project built against an installed graspsim (tests/install/install_test.cmake):
# find_package(graspsim) with CMAKE_PREFIX_PATH=<prefix>, then one quasistatic analysis and one experiment run.
cmake_minimum_required(VERSION 3.22)
project(graspsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(graspsim 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE graspsim::experiment)
target_compile_definitions(consumer PRIVATE GRASPSIM_SCENES_DIR="${graspsim_SCENES_DIR}")
