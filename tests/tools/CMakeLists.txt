unbolt_add_test(test_cli
    SOURCES test_cli.cpp
    LIBS unbolt::assets unbolt::core nlohmann_json::nlohmann_json)
add_dependencies(test_cli unbolt)
