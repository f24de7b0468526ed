# unbolt::planners — depends on OMPL and Eigen only.
add_library(unbolt_planners
    TranslationView.cpp
    SphereSampler.cpp
    ScaleSearch.cpp
    PcaCylinderSampler.cpp
    SlidingWindowUcb.cpp
    MabRrtTrace.cpp
    TreeFingerprint.cpp
    MabRrt.cpp
    MabRrtProbes.cpp
    MabRrtRotation.cpp
    MabRrtScrew.cpp
    MabRrtConnect.cpp
    MabRrtTurnScan.cpp
    MabRrtExtensions.cpp
    mabrrt/Context.cpp
    mabrrt/PhaseBudget.cpp
    mabrrt/BudgetedPhases.cpp
    mabrrt/LocalScale.cpp
    mabrrt/Params.cpp)
add_library(unbolt::planners ALIAS unbolt_planners)
target_include_directories(unbolt_planners PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(unbolt_planners PUBLIC unbolt::ompl)
target_compile_features(unbolt_planners PUBLIC cxx_std_17)
