# tools/: the `unbolt` command line, the OSMesa renderer.
add_subdirectory(render)
add_subdirectory(view)

add_library(unbolt_cli STATIC
    unbolt/Args.cpp
    unbolt/SceneSource.cpp
    unbolt/OmplAppCli.cpp
    unbolt/CmdScenarios.cpp
    unbolt/CmdInfo.cpp
    unbolt/CmdExport.cpp
    unbolt/CmdPlan.cpp
    unbolt/PlanPipeline.cpp
    unbolt/PlanPipelineWarnings.cpp
    unbolt/BenchData.cpp
    unbolt/BenchRuns.cpp
    unbolt/CmdBench.cpp
    unbolt/BenchSequence.cpp
    unbolt/CmdBenchMerge.cpp
    unbolt/CmdBenchSlurm.cpp
    unbolt/CmdRender.cpp
    unbolt/CmdRenderCaption.cpp
    unbolt/ImageOptions.cpp
    unbolt/CmdReplay.cpp
    unbolt/CmdReplaySequence.cpp
    unbolt/CmdView.cpp unbolt/CmdReport.cpp
    unbolt/CmdDisassemble.cpp
)
target_include_directories(unbolt_cli PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include)
target_link_libraries(unbolt_cli PUBLIC unbolt::sequence unbolt::registry unbolt::baselines unbolt::assets unbolt::core
                                        unbolt::render unbolt::sim unbolt::view
                                 PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json)
# The merge job of `unbolt bench --slurm` draws the success-rate plot with this folder's script (an installed
# unbolt uses <prefix>/share/unbolt/plots instead: CmdBenchSlurm.cpp plotsDir).
target_compile_definitions(unbolt_cli PRIVATE UNBOLT_PLOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/plots")

add_executable(unbolt unbolt/main.cpp)
target_link_libraries(unbolt PRIVATE unbolt_cli spdlog::spdlog)

# The data behind the paper's 2-D figures (drawn by tools/plots/*.py).
add_executable(unbolt-figure-data plots/figure_data.cpp)
target_link_libraries(unbolt-figure-data PRIVATE unbolt_cli nlohmann_json::nlohmann_json)

# cmake --install: the command line and the plot scripts (the package's "runtime" component; the libraries,
# headers and CMake package are "dev": cmake/UnboltInstall.cmake).
include(GNUInstallDirs)
install(TARGETS unbolt unbolt-figure-data RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
file(GLOB UNBOLT_PLOT_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.py)
install(PROGRAMS ${UNBOLT_PLOT_SCRIPTS} DESTINATION ${CMAKE_INSTALL_DATADIR}/unbolt/plots COMPONENT runtime)
