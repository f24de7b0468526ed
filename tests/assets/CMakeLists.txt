# assets/ tests: primitives, peg-in-bore, the sixteen built-in scenarios (straight, bending, rotation), 2-D environments and maps.
find_package(PNG REQUIRED)  # the map test writes a PNG
unbolt_add_test(test_assets
    SOURCES test_primitives.cpp test_scenarios.cpp test_rotation_scenarios.cpp test_environments2d.cpp
    LIBS unbolt::assets unbolt::core PNG::PNG)
# The twisting puzzles (a family apart from the sixteen built-ins): geometry, reference paths, probes.
unbolt_add_test(test_puzzles
    SOURCES test_puzzles.cpp
    LIBS unbolt::assets unbolt::core)
