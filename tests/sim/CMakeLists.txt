unbolt_add_test(test_sim
    SOURCES test_sim_world.cpp test_replay.cpp test_path_file.cpp
    LIBS unbolt::sim unbolt::assets unbolt::core unbolt_test_geometry)

unbolt_add_test(test_physics_planners
    SOURCES test_physics_planners.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::sim unbolt::assets unbolt::core)

unbolt_add_test(test_replay_cli
    SOURCES test_replay_cli.cpp
    LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_replay_cli unbolt)
