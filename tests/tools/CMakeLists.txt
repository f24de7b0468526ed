unbolt_add_test(test_cli
    SOURCES test_cli.cpp
    LIBS unbolt::assets unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli unbolt)
target_compile_definitions(test_cli PRIVATE UNBOLT_PROJECT_VERSION="${PROJECT_VERSION}")

# bench / bench-merge end to end: runs the real ompl_benchmark_statistics (ompl-demos) and sqlite3.
unbolt_add_test(test_bench
    SOURCES test_bench.cpp
    LIBS unbolt::core)
add_dependencies(test_bench unbolt)

# bench --clearances (sweeps) and bench --assemblies DIR (a folder of assemblies), end to end.
unbolt_add_test(test_bench_sweep
    SOURCES test_bench_sweep.cpp
    LIBS unbolt::core)
add_dependencies(test_bench_sweep unbolt)

# render / plan --render end to end; reads the PNGs back with the renderer's libpng reader.
unbolt_add_test(test_render
    SOURCES test_render.cpp
    LIBS unbolt::render unbolt::core)
add_dependencies(test_render unbolt)

# The plotting pipeline: unbolt-figure-data and tools/plots/*.py (python3-matplotlib).
unbolt_add_test(test_plots
    SOURCES test_plots.cpp
    LIBS unbolt::core)
target_compile_definitions(test_plots PRIVATE UNBOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_plots unbolt unbolt-figure-data)

# bench --slurm: against a stand-in sbatch, and end to end on a single-node Slurm the test starts (munged,
# slurmctld, slurmd from Debian's slurmctld slurmd slurm-client munge); skips if those cannot start.
unbolt_add_test(test_slurm
    SOURCES test_slurm.cpp)
add_dependencies(test_slurm unbolt)

# Issue 8: same seed, same tree and path, for every registered planner (plan runs and bench --jobs).
unbolt_add_test(test_determinism
    SOURCES test_determinism.cpp
    LIBS unbolt::registry nlohmann_json::nlohmann_json)
add_dependencies(test_determinism unbolt)

unbolt_add_test(test_time_limit
    SOURCES test_time_limit.cpp
    LIBS unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_time_limit unbolt)
# Issue 17: plan simplifies by default (kept only if it passes the final check), path quality, trajectory.
unbolt_add_test(test_simplify
    SOURCES test_simplify.cpp
    LIBS unbolt::assets unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_simplify unbolt)

# plan and bench --param NAME=VALUE: set, checked, recorded (result.json, bench.json, the OMPL logs).
unbolt_add_test(test_params
    SOURCES test_params.cpp
    LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_params unbolt)

# bkpiece-fcl and rrtconnect-fcl (OMPL.app's setup): an easy built-in solved; a path through a thin wall rejected.
unbolt_add_test(test_fcl_reference
    SOURCES test_fcl_reference.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::assets unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_fcl_reference unbolt)

# OMPL.app problem files end to end: export --omplapp, --problem, --insert, --export-omplapp, bad files.
unbolt_add_test(test_omplapp_cli
    SOURCES test_omplapp_cli.cpp
    LIBS unbolt::assets unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_omplapp_cli unbolt)

# plan's warning for a path deep in the fixed parts along its length; info's intake report (order, counts, words).
unbolt_add_test(test_verdict_messages
    SOURCES test_verdict_messages.cpp
    LIBS unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_verdict_messages unbolt)
