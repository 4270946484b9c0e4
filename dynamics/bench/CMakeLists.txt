add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE dynamics core)
target_compile_definitions(bench_dynamics PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")

add_executable(bench_early_end bench_early_end.cpp)
target_link_libraries(bench_early_end PRIVATE dynamics core Threads::Threads)
target_compile_definitions(bench_early_end PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")

# DART 6.12 (libdart-dev) on the analytic cases of docs/design.md section 7a, beside Bullet and
# MuJoCo: a benchmark only, built when DART is installed.
find_package(DART 6 CONFIG QUIET COMPONENTS dart)
if(DART_FOUND)
  add_executable(bench_dart bench_dart.cpp)
  target_link_libraries(bench_dart PRIVATE dynamics core dart)
  target_include_directories(bench_dart PRIVATE ${GRASPSIM_SOURCE_DIR})
else()
  message(STATUS "DART 6 not found (libdart-dev): bench_dart is not built")
endif()
