# A standalone client of an installed unbolt: plans its own OMPL problem with unbolt::planners::MabRrt.
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=<unbolt's install prefix>   (not needed for /usr)
#   cmake --build build-example && build-example/slot_escape
cmake_minimum_required(VERSION 3.22)
project(unbolt_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(unbolt REQUIRED)

add_executable(slot_escape slot_escape.cpp)
# unbolt::planners needs OMPL and Eigen only: no Bullet, no assimp.
target_link_libraries(slot_escape PRIVATE unbolt::planners)
