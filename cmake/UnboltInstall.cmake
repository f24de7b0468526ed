# Install rules and the CMake package (issue 19). Included by the root CMakeLists after every folder.
#
# Public headers go to <prefix>/include/unbolt/<folder>/; the exported targets put both <prefix>/include/unbolt
# (for today's <planners/MabRrt.h>) and <prefix>/include (for the namespaced <unbolt/planners/MabRrt.h>, the
# documented form) on their include path. Each library is one export set and one component of the package, so a
# client of unbolt::planners alone loads, finds and links OMPL + Eigen only.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(UNBOLT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/unbolt)
set(UNBOLT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/unbolt)

# unbolt_install_library(FOLDER TARGETS t... [PRIVATE_HEADERS h...]): the targets (exported as unbolt::<name
# without the unbolt_ prefix>) into export set unbolt-FOLDER-targets, and FOLDER's headers (except detail/ and
# the PRIVATE_HEADERS) into include/unbolt/FOLDER.
function(unbolt_install_library folder)
    cmake_parse_arguments(I "" "" "TARGETS;PRIVATE_HEADERS" ${ARGN})
    foreach(t IN LISTS I_TARGETS)
        string(REGEX REPLACE "^unbolt_" "" name ${t})
        set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
    endforeach()
    install(TARGETS ${I_TARGETS} EXPORT unbolt-${folder}-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${UNBOLT_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_INCLUDEDIR})
    set(excludes PATTERN detail EXCLUDE)
    foreach(h IN LISTS I_PRIVATE_HEADERS)
        list(APPEND excludes PATTERN ${h} EXCLUDE)
    endforeach()
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${UNBOLT_INSTALL_INCLUDEDIR}/${folder}
        COMPONENT dev FILES_MATCHING PATTERN "*.h" ${excludes})
    install(EXPORT unbolt-${folder}-targets NAMESPACE unbolt:: DESTINATION ${UNBOLT_INSTALL_CMAKEDIR}
        COMPONENT dev)
endfunction()

# In dependency order (a component's targets file needs the ones before it).
unbolt_install_library(planners TARGETS unbolt_ompl unbolt_planners)
unbolt_install_library(core TARGETS unbolt_bullet unbolt_core PRIVATE_HEADERS BulletShapes.h)
unbolt_install_library(assets TARGETS unbolt_assets)
unbolt_install_library(sim TARGETS unbolt_sim)
unbolt_install_library(baselines TARGETS unbolt_baselines)
unbolt_install_library(registry TARGETS unbolt_registry)
unbolt_install_library(sequence TARGETS unbolt_sequence)
install(FILES ${PROJECT_BINARY_DIR}/include/unbolt/Version.h DESTINATION ${UNBOLT_INSTALL_INCLUDEDIR} COMPONENT dev)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/unbolt-config.cmake.in
    ${PROJECT_BINARY_DIR}/unbolt-config.cmake INSTALL_DESTINATION ${UNBOLT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/unbolt-config-version.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/unbolt-config.cmake ${PROJECT_BINARY_DIR}/unbolt-config-version.cmake
    DESTINATION ${UNBOLT_INSTALL_CMAKEDIR} COMPONENT dev)
