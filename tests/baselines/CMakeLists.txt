unbolt_add_test(test_planner_contract
    SOURCES test_planner_contract.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::assets unbolt::core)
unbolt_add_test(test_geometric_baselines
    SOURCES test_sampler_rrt.cpp test_matevec_trrt.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::assets unbolt::core)
unbolt_add_test(test_rotation_clearances
    SOURCES test_rotation_clearances.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::assets unbolt::core)
unbolt_add_test(test_mabrrt_records
    SOURCES test_mabrrt_records.cpp
    LIBS unbolt::registry unbolt::baselines unbolt::assets unbolt::core)
