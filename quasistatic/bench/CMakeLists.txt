# Benchmarks of the quasistatic library: executables that print figures, no pass/fail.
add_executable(bench_qp bench_qp.cpp)
target_link_libraries(bench_qp PRIVATE quasistatic Threads::Threads)
