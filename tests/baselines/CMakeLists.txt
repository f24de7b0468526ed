unbolt_add_test(test_planner_contract
    SOURCES test_planner_contract.cpp
    LIBS unbolt::baselines unbolt::assets unbolt::core)
