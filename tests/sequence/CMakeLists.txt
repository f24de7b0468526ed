# Whole disassembly (sequence/) and the built-in multi-part assemblies (assets/Assemblies.h).
unbolt_add_test(test_sequence
    SOURCES test_assemblies.cpp test_sequence.cpp
    LIBS unbolt::sequence unbolt::assets unbolt::core)
