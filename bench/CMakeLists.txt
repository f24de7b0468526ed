# benchmarks

# planners: MabRrt vs RRT on the analytic bore
add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE unbolt::planners benchmark::benchmark)
