cmake_minimum_required(VERSION 3.22)
project(unbolt VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(UNBOLT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(UNBOLT_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(UNBOLT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(UNBOLT_FUZZ "Build the fuzz targets with libFuzzer, ASan and UBSan (clang only; tools/fuzz.sh)" OFF)
option(UNBOLT_BUILD_PYTHON "Build the unbolt Python package (pybind11) into build/python (python/)" ON)

add_compile_options(-Wall -Wextra)
if(UNBOLT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

if(UNBOLT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "UNBOLT_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
    endif()
    # Every library gets coverage instrumentation; only the fuzz targets link libFuzzer's main.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)  # mesh-mesh BVH collision: the verdict on the original triangles
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

# OMPL's CMake config exports variables, not targets: wrap it once (the installed package config fills in
# the wrapper from the client's own find_package(ompl): cmake/unbolt-config.cmake.in).
add_library(unbolt_ompl INTERFACE)
target_include_directories(unbolt_ompl SYSTEM INTERFACE "$<BUILD_INTERFACE:${OMPL_INCLUDE_DIRS}>")
target_link_libraries(unbolt_ompl INTERFACE "$<BUILD_INTERFACE:${OMPL_LIBRARIES}>" Eigen3::Eigen)
add_library(unbolt::ompl ALIAS unbolt_ompl)

# Bullet in double precision, plus the extras (HACD) built for it.
add_library(unbolt_bullet INTERFACE)
target_link_libraries(unbolt_bullet INTERFACE $<BUILD_INTERFACE:PkgConfig::BULLET>)
target_compile_definitions(unbolt_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
add_library(unbolt::bullet ALIAS unbolt_bullet)

# The version of `unbolt --version`, result.json and the package: <unbolt/Version.h>.
configure_file(cmake/Version.h.in ${PROJECT_BINARY_DIR}/include/unbolt/Version.h @ONLY)

add_subdirectory(core)
add_subdirectory(planners)
add_subdirectory(assets)
add_subdirectory(sim)
add_subdirectory(baselines)
add_subdirectory(registry)
add_subdirectory(sequence)
add_subdirectory(tools)
include(cmake/UnboltInstall.cmake)
include(cmake/UnboltPackage.cmake)

if(UNBOLT_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
if(UNBOLT_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
# After tests: the replay of each fuzz corpus is a CTest test.
add_subdirectory(fuzz)
if(UNBOLT_BUILD_PYTHON AND (UNBOLT_SANITIZE OR UNBOLT_FUZZ))
    # python3 would load an ASan-instrumented extension only with the ASan runtime preloaded.
    message(STATUS "unbolt: Python module not built (UNBOLT_SANITIZE or UNBOLT_FUZZ is on: python3 would need the ASan runtime preloaded)")
elseif(UNBOLT_BUILD_PYTHON)
    add_subdirectory(python)
endif()
