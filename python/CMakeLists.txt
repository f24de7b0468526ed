# python/: the `unbolt` Python package (pybind11), built into <build>/python/unbolt/ so that
# PYTHONPATH=<build>/python python3 -c "import unbolt" works; its pytest suite runs under CTest.
# Debian's interpreter by default: the one whose python3-numpy / python3-pytest / python3-pybind11 are installed.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the unbolt module is built for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG QUIET)
set(missing "")
if(NOT Python_FOUND)
    list(APPEND missing "python3-dev (Python ${Python_EXECUTABLE} with its headers)")
endif()
if(NOT pybind11_FOUND)
    list(APPEND missing "pybind11-dev (pybind11's CMake config)")
endif()
if(missing)
    list(JOIN missing ", " missing)
    message(FATAL_ERROR "unbolt's Python package needs ${missing}: run tools/install-deps.sh, "
                        "or configure with -DUNBOLT_BUILD_PYTHON=OFF")
endif()

set(UNBOLT_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/unbolt)
pybind11_add_module(unbolt_python MODULE module.cpp)
set_target_properties(unbolt_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${UNBOLT_PYTHON_DIR})
target_link_libraries(unbolt_python PRIVATE unbolt_cli spdlog::spdlog)
# The pure-Python part beside it (copied again whenever it changes), and where bench() finds the unbolt
# executable: the built one here, the installed one in an installed package.
configure_file(unbolt/__init__.py ${UNBOLT_PYTHON_DIR}/__init__.py COPYONLY)
file(GENERATE OUTPUT ${UNBOLT_PYTHON_DIR}/_paths.py CONTENT "UNBOLT_CLI = \"$<TARGET_FILE:unbolt>\"\n")
include(GNUInstallDirs)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
     CONTENT "UNBOLT_CLI = \"${CMAKE_INSTALL_FULL_BINDIR}/unbolt\"\n")
configure_file(unbolt/sequence.py ${UNBOLT_PYTHON_DIR}/sequence.py COPYONLY)

# Installing: -DUNBOLT_INSTALL_PYTHON=ON puts the package into UNBOLT_PYTHON_INSTALL_DIR on `cmake --install`
# (default <prefix>/lib/python3.X/dist-packages: /usr/local/lib/python3.11/dist-packages is on Debian's sys.path).
# Without it the rules exist only as the component "python": cmake --install build --component python.
option(UNBOLT_INSTALL_PYTHON "Install the unbolt Python package with `cmake --install`" OFF)
set(UNBOLT_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the unbolt Python package is installed (relative: under CMAKE_INSTALL_PREFIX)")
if(UNBOLT_INSTALL_PYTHON)
    set(exclude "")
else()
    set(exclude EXCLUDE_FROM_ALL)
endif()
install(TARGETS unbolt_python LIBRARY DESTINATION ${UNBOLT_PYTHON_INSTALL_DIR}/unbolt COMPONENT python ${exclude})
install(FILES unbolt/__init__.py unbolt/sequence.py ${CMAKE_CURRENT_BINARY_DIR}/install/_paths.py
        DESTINATION ${UNBOLT_PYTHON_INSTALL_DIR}/unbolt COMPONENT python ${exclude})
message(STATUS "unbolt: Python module for ${Python_EXECUTABLE} (${Python_VERSION}) in ${UNBOLT_PYTHON_DIR}; "
               "installed by `cmake --install`: ${UNBOLT_INSTALL_PYTHON} (UNBOLT_INSTALL_PYTHON)")

if(UNBOLT_BUILD_TESTS)
    # One CTest test per pytest file, so ctest -j runs them side by side.
    foreach(suite test_plan test_scenes test_errors test_install test_quickstart test_output test_disassemble)
        add_test(NAME python.${suite}
                 COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${suite}
                         ${CMAKE_CURRENT_SOURCE_DIR}/tests/${suite}.py)
        set_tests_properties(python.${suite} PROPERTIES TIMEOUT 300
            ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};UNBOLT_CLI=$<TARGET_FILE:unbolt>;UNBOLT_BUILD_DIR=${PROJECT_BINARY_DIR}")
    endforeach()
endif()
