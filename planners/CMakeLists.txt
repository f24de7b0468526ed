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
    MabRrtRotation.cpp
    MabRrtExtensions.cpp
    mabrrt/BudgetedPhases.cpp
    mabrrt/Context.cpp
    mabrrt/Core.cpp
    mabrrt/Params.cpp
    mabrrt/PhaseBudget.cpp
    mabrrt/Tree.cpp
    mabrrt/ext/AxisProbes.cpp
    mabrrt/ext/ConnectArm.cpp
    mabrrt/ext/LocalScale.cpp
    mabrrt/ext/Probes.cpp
    mabrrt/ext/Reanchoring.cpp
    mabrrt/ext/RotationArm.cpp
    mabrrt/ext/ScrewProbe.cpp
    mabrrt/ext/ScrewWalks.cpp
    mabrrt/ext/TurnScan.cpp)
add_library(unbolt::planners ALIAS unbolt_planners)
target_include_directories(unbolt_planners PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(unbolt_planners PUBLIC unbolt::ompl)
target_compile_features(unbolt_planners PUBLIC cxx_std_17)
