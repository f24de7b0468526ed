include(GoogleTest)

# unbolt_add_test(NAME SOURCES... LIBS libs...): one GoogleTest executable, its tests found by CTest.
function(unbolt_add_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE UNBOLT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               UNBOLT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(planners)
add_subdirectory(assets)
add_subdirectory(baselines)
add_subdirectory(registry)
add_subdirectory(sim)
add_subdirectory(tools)
add_subdirectory(view)
add_subdirectory(sequence)

add_library(unbolt_test_geometry STATIC core/TestGeometry.cpp)
target_include_directories(unbolt_test_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_test_geometry PUBLIC unbolt::core)

unbolt_add_test(test_core
    SOURCES core/test_mesh.cpp core/test_collision.cpp core/test_goal_problem.cpp
            core/test_assembly_folder.cpp core/test_decomposition.cpp core/test_atomic_file.cpp
            core/test_trust.cpp core/test_load.cpp core/test_motion.cpp core/test_collision_tree.cpp
            core/test_revalid.cpp core/test_piece_axes.cpp
    LIBS unbolt_test_geometry unbolt::core unbolt::bullet)

unbolt_add_test(test_core_peg
    SOURCES core/test_peg_in_bore.cpp
    LIBS unbolt::assets unbolt::core)

# Issue 19: cmake --install into a temporary prefix, then build and run examples/ (unbolt::planners alone, must
# solve) and tests/install (every component) against it. Not under sanitizers: the clients are built without them.
if(NOT UNBOLT_SANITIZE AND NOT UNBOLT_FUZZ)
    add_test(NAME install_and_examples COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-install.sh --build ${PROJECT_BINARY_DIR})
    set_tests_properties(install_and_examples PROPERTIES TIMEOUT 600)
endif()
# core/PathQuality: simplification on the 2-D tunnel (MAB-RRT's raw path), clearance, trajectory export.
unbolt_add_test(test_path_quality
    SOURCES core/test_path_quality.cpp
    LIBS unbolt_test_geometry unbolt::assets unbolt::planners unbolt::core)

# OMPL.app problem files, goal poses, the .path format (core/OmplApp*, PoseGoal, ReversedPlanner).
unbolt_add_test(test_omplapp
    SOURCES core/test_omplapp.cpp
    LIBS unbolt_test_geometry unbolt::core)
