# unbolt::baselines — the baseline planners.
add_library(unbolt_baselines PhysicsPlanner.cpp SamplerRrt.cpp MateVecTrrt.cpp FclReference.cpp BkRrt.cpp
    DisassemblyBfs.cpp)
add_library(unbolt::baselines ALIAS unbolt_baselines)
target_include_directories(unbolt_baselines PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_baselines PUBLIC unbolt::planners unbolt::core unbolt::ompl
                      unbolt::sim PRIVATE fcl)
