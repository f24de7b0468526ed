# unbolt::sequence — whole disassembly: which part comes out next, each part's path, the sequence baselines.
add_library(unbolt_sequence
    Assembly.cpp
    Blocking.cpp
    Candidate.cpp
    StepCheck.cpp
    SequencePlanner.cpp
    Strategies.cpp
    SequenceJson.cpp
    SequenceFile.cpp
)
add_library(unbolt::sequence ALIAS unbolt_sequence)
target_include_directories(unbolt_sequence PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_sequence PUBLIC unbolt::registry unbolt::baselines unbolt::core PRIVATE nlohmann_json::nlohmann_json)
