# unbolt::assets — procedural built-in scenarios (exact convex pieces), 2-D environments, maps.
find_package(PNG REQUIRED)
add_library(unbolt_assets
    Primitives.cpp
    PegInBore.cpp
    Scenarios.cpp
    socket.cpp
    eye_bolt.cpp
    u_bolt.cpp
    motor_flange.cpp
    gear_reducer.cpp
    t_bolt.cpp
    ring_bolt.cpp
    cross_pin.cpp
    bent_passages.cpp
    rotation_scenarios.cpp
    Puzzles.cpp
    puzzle_alpha.cpp
    puzzle_trap.cpp
    puzzle_buzz_wire.cpp
    puzzle_twisted_slot.cpp
    Environments2D.cpp
    Assemblies.cpp
    stacks.cpp
    burr.cpp
)
add_library(unbolt::assets ALIAS unbolt_assets)
target_include_directories(unbolt_assets PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_assets PUBLIC unbolt::core PRIVATE PNG::PNG)
