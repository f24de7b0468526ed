# Debian packages with CPack (issue 19): `cpack -G DEB` in the build folder writes
#   unbolt_<version>-1_<arch>.deb      the command line and the plot scripts (component "runtime"), its Depends
#                                      computed by dpkg-shlibdeps from the binaries (Debian's runtime libraries);
#   unbolt-dev_<version>-1_<arch>.deb  libraries, headers and the CMake package (component "dev").
# `apt install ./unbolt_*.deb` on Debian 12 installs /usr/bin/unbolt with every library it needs.
set(CPACK_PACKAGE_NAME unbolt)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "unbolt")
set(CPACK_PACKAGE_CONTACT "unbolt maintainers <unbolt@localhost>")
# (No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPackDeb would put it above each component's own summary line.)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME unbolt)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "plans how to pull a part out of an assembly through sub-millimetre clearances
The unbolt command line: MAB-RRT and the baselines of the paper, physical replay in Bullet, renders,
benchmarks (also as a Slurm job array), and the plot scripts in /usr/share/unbolt/plots.")
# The plot scripts and the Slurm merge job's plot run /usr/bin/python3 with matplotlib; `bench --slurm` needs
# Slurm's sbatch; bench's OMPL logs turn into Planner Arena's database with ompl-demos' ompl_benchmark_statistics;
# `unbolt view` inlines libjs-three's three.js into its pages.
# Render captions are set in DejaVu Sans (fonts-dejavu-core), read at run time; without it renders have none.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "python3, python3-matplotlib, libjs-three, fonts-dejavu-core")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SUGGESTS "slurm-client, ompl-demos")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME unbolt-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEV_DESCRIPTION "C++ libraries, headers and CMake package of unbolt
find_package(unbolt) and link unbolt::planners (MAB-RRT for OMPL; OMPL + Eigen only) or unbolt::core,
unbolt::assets, unbolt::sim, unbolt::baselines, unbolt::registry. Static libraries; headers as <unbolt/planners/MabRrt.h>.")
# unbolt::planners: OMPL (whose CMake config names the Boost libraries) and Eigen. The other components need the
# development packages of Bullet, assimp, spdlog, nlohmann-json and libpng (find_package(unbolt) says which).
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "cmake, libompl-dev, libeigen3-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev")
set(CPACK_DEBIAN_DEV_PACKAGE_RECOMMENDS
    "libbullet-dev, libbullet-extras-dev, libassimp-dev, libfcl-dev, libspdlog-dev, libfmt-dev, nlohmann-json3-dev, libpng-dev, pkg-config")

include(CPack)
