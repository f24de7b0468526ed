# assets/ tests: primitives, peg-in-bore, the eight built-in scenarios, 2-D environments and maps.
unbolt_add_test(test_assets
    SOURCES test_primitives.cpp test_scenarios.cpp
    LIBS unbolt::assets unbolt::core)
