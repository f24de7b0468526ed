# Fuzz targets (issue 8): one LLVMFuzzerTestOneInput per input format unbolt reads.
# With UNBOLT_FUZZ=ON (clang) they link libFuzzer (tools/fuzz.sh runs them for a time budget); in every
# other build they link ReplayMain.cpp, and CTest replays the seed corpus and every crash input kept in
# corpus/<target>/ as a regression test.
set(UNBOLT_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(unbolt_add_fuzzer name)
    cmake_parse_arguments(F "" "" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
    add_executable(fuzz_${name} ${F_SOURCES})
    target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
    target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFINITIONS})
    if(UNBOLT_FUZZ)
        target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    else()
        target_sources(fuzz_${name} PRIVATE ReplayMain.cpp)
    endif()
    add_dependencies(unbolt_fuzzers fuzz_${name})
    if(UNBOLT_BUILD_TESTS AND NOT UNBOLT_FUZZ)
        add_test(NAME fuzz_regression_${name} COMMAND fuzz_${name} ${UNBOLT_FUZZ_CORPUS}/${name})
        set_tests_properties(fuzz_regression_${name} PROPERTIES TIMEOUT 300)
    endif()
endfunction()

add_custom_target(unbolt_fuzzers)
unbolt_add_fuzzer(mesh_obj SOURCES fuzz_mesh.cpp LIBS unbolt::core DEFINITIONS UNBOLT_FUZZ_FORMAT="obj")
unbolt_add_fuzzer(mesh_stl SOURCES fuzz_mesh.cpp LIBS unbolt::core DEFINITIONS UNBOLT_FUZZ_FORMAT="stl")
unbolt_add_fuzzer(scenario_json SOURCES fuzz_scenario_json.cpp LIBS unbolt::core)
unbolt_add_fuzzer(path_csv SOURCES fuzz_path_csv.cpp LIBS unbolt::sim unbolt::assets unbolt::core)
unbolt_add_fuzzer(omplapp_cfg SOURCES fuzz_omplapp_cfg.cpp LIBS unbolt::core)
unbolt_add_fuzzer(map_image SOURCES fuzz_map_image.cpp LIBS unbolt::assets unbolt::core)
