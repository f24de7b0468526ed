# Whole disassembly (sequence/) and the built-in multi-part assemblies (assets/Assemblies.h).
unbolt_add_test(test_sequence
    SOURCES test_assemblies.cpp test_sequence.cpp test_step_check.cpp
    LIBS unbolt::sequence unbolt::assets unbolt::core)

# `unbolt disassemble` end to end (runs the built binary).
unbolt_add_test(test_disassemble_cli
    SOURCES test_disassemble_cli.cpp
    LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_disassemble_cli unbolt)
