# A client of every component of an installed unbolt (tools/check-install.sh builds it; not part of the build).
cmake_minimum_required(VERSION 3.22)
project(unbolt_all_components LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(unbolt REQUIRED COMPONENTS planners core assets sim baselines registry sequence)
add_executable(all_components all_components.cpp)
target_link_libraries(all_components PRIVATE unbolt::sequence unbolt::registry unbolt::baselines unbolt::assets unbolt::sim unbolt::core
                      unbolt::planners)
