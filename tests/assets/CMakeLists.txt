# assets/ tests: primitives, peg-in-bore, the sixteen built-in scenarios (straight, bending, rotation), 2-D environments and maps.
find_package(PNG REQUIRED)  # the map test writes a PNG
unbolt_add_test(test_assets
    SOURCES test_primitives.cpp test_scenarios.cpp test_rotation_scenarios.cpp test_environments2d.cpp
    LIBS unbolt::assets unbolt::core PNG::PNG)
