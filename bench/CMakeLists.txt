# benchmarks

# planners: MabRrt vs RRT on the analytic bore
add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE unbolt::planners benchmark::benchmark)

# core: collision queries, unbolt's checker vs contactPairTest vs the GJK floor
add_executable(bench_collision bench_collision.cpp)
target_link_libraries(bench_collision PRIVATE unbolt::assets unbolt::core unbolt::bullet benchmark::benchmark)

# sim: Bullet steps per second on gear-reducer, frames, replay
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE unbolt::sim unbolt::assets unbolt::core benchmark::benchmark)

# core: the geometry checks of issue 13 (surface pieces, the triangle verdict, tori motions vs FCL discrete)
add_executable(bench_geometry bench_geometry.cpp)
target_link_libraries(bench_geometry PRIVATE unbolt::assets unbolt::baselines unbolt::core benchmark::benchmark)
# core/PathQuality on the 8 scenarios: final path length vs the reference path, simplification vs planning time
add_executable(bench_simplify bench_simplify.cpp)
target_link_libraries(bench_simplify PRIVATE unbolt::registry unbolt::assets unbolt::core)
# core: the disassembled-goal test on every built-in scenario (start, halfway, end of the reference path)
add_executable(bench_goal bench_goal.cpp)
target_link_libraries(bench_goal PRIVATE unbolt::assets unbolt::core benchmark::benchmark)
# core: load time, peak memory, pieces and query time of CAD-sized meshes (pipe, gear, open shell; 1k-300k triangles)
add_executable(bench_load bench_load.cpp)
target_link_libraries(bench_load PRIVATE unbolt::core)
# core: the final re-validation of a saved path, pieces and triangles timed apart
add_executable(bench_revalid bench_revalid.cpp)
target_link_libraries(bench_revalid PRIVATE unbolt::sim unbolt::assets unbolt::core)
# planners: planning time alone of scenarios x planners, in one process (the loop to profile)
add_executable(bench_solve bench_solve.cpp)
target_link_libraries(bench_solve PRIVATE unbolt::registry unbolt::assets unbolt::core)
