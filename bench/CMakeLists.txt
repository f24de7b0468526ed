# benchmarks

# planners: MabRrt vs RRT on the analytic bore
add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE unbolt::planners benchmark::benchmark)

# core: collision queries, unbolt's checker vs contactPairTest vs the GJK floor
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE unbolt::assets unbolt::core unbolt::bullet benchmark::benchmark)
