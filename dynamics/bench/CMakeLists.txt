add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE dynamics core)
target_compile_definitions(bench_dynamics PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")

add_executable(bench_early_end bench_early_end.cpp)
target_link_libraries(bench_early_end PRIVATE dynamics core Threads::Threads)
target_compile_definitions(bench_early_end PRIVATE GRASPSIM_SOURCE_DIR="${GRASPSIM_SOURCE_DIR}")
