# unbolt::core — scene model, mesh I/O, convex pieces, Bullet collision, OMPL problem setup.
add_library(unbolt_core
    AssemblyFolder.cpp
    MeshSoup.cpp
    AtomicFile.cpp
    CollisionChecker.cpp
    PieceTree.cpp
    PieceAxes.cpp
    ConvexPiece.cpp
    Decomposition.cpp
    LoadProgress.cpp
    DisassembledGoal.cpp
    OmplAppConfig.cpp
    OmplAppMesh.cpp
    OmplAppProblem.cpp
    PoseGoal.cpp
    ReversedPlanner.cpp
    Mesh.cpp
    MeshIO.cpp
    MeshShapes.cpp
    MeshQueries.cpp
    MeshRepair.cpp
    MotionValidator.cpp
    PathCheck.cpp
    PathQuality.cpp
    Problem.cpp
    Scene.cpp
    ToleranceRule.cpp
    TriangleChecker.cpp
)
add_library(unbolt::core ALIAS unbolt_core)
target_include_directories(unbolt_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_core
    PUBLIC unbolt::ompl Eigen3::Eigen Threads::Threads
    PRIVATE unbolt::bullet fcl HACD-float64 assimp::assimp spdlog::spdlog nlohmann_json::nlohmann_json)
