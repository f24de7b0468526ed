# configurePlanner: make_shared<MabRrt>(si) plus it is the registry's (the benchmarked) mabrrt.
unbolt_add_test(test_registry
    SOURCES test_configure_planner.cpp
    LIBS unbolt::registry unbolt::assets unbolt::core)
