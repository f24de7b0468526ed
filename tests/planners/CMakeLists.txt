# planners/ tests: OMPL problems defined by plain validity checkers (no Bullet, no core).
add_library(unbolt_planners_test_problems STATIC AnalyticProblems.cpp AnalyticScrew.cpp)
target_link_libraries(unbolt_planners_test_problems PUBLIC unbolt::planners)
target_include_directories(unbolt_planners_test_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

unbolt_add_test(test_planners_translation_view SOURCES TestTranslationView.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_sphere_sampler SOURCES TestSphereSampler.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_scale_search SOURCES TestScaleSearch.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_pca_cylinder SOURCES TestPcaCylinderSampler.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_sw_ucb SOURCES TestSlidingWindowUcb.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_mabrrt SOURCES TestMabRrt.cpp TestMabRrtRotation.cpp TestMabRrtProbes.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_mabrrt_budget SOURCES TestMabRrtPhaseBudget.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_mabrrt_local SOURCES TestMabRrtLocalScale.cpp LIBS unbolt_planners_test_problems)
unbolt_add_test(test_planners_mabrrt_params SOURCES TestMabRrtParams.cpp LIBS unbolt_planners_test_problems)
target_compile_definitions(test_planners_mabrrt_params PRIVATE UNBOLT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# docs/parameters.md, generated from planners/mabrrt/ParamTable.h: `cmake --build build --target parameters_md`
add_executable(unbolt_parameter_reference ParameterReference.cpp)
target_link_libraries(unbolt_parameter_reference PRIVATE unbolt::planners)
target_include_directories(unbolt_parameter_reference PRIVATE ${PROJECT_SOURCE_DIR})
add_custom_target(parameters_md
    COMMAND unbolt_parameter_reference > ${PROJECT_SOURCE_DIR}/docs/parameters.md
    DEPENDS unbolt_parameter_reference
    COMMENT "writing docs/parameters.md from planners/mabrrt/ParamTable.h")
