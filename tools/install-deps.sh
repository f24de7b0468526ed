#!/usr/bin/env bash
# Installs every Debian package unbolt needs to build, test, benchmark and plot (and Slurm, for
# `unbolt bench --slurm` and its test, which configures and starts a single-node Slurm of its own). The plots and the
# Python package (python/, pybind11) use Debian's /usr/bin/python3 with these python3-* packages.
# ffmpeg is only run by `--animate FILE.mp4` (on top of the rest it adds 89 packages, 156 MB); it is here so
# that CI tests the MP4 path too. Without it unbolt builds and writes GIFs (libgif-dev); MP4 exits 2 saying so.
# libjs-three is read by `unbolt view` at run time; chromium only runs the browser tests (tests/view, skipped without it).
# Run as root on Debian 12. Idempotent: packages already present are left as they are.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps.sh: must run as root (apt-get needs it); try: sudo $0" >&2
    exit 2
fi

packages=(
    build-essential cmake pkg-config git
    file  # CPack's .deb (cpack -G DEB) finds the binaries for dpkg-shlibdeps with it
    libompl-dev ompl-demos libfcl-dev
    libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    libbullet-dev libbullet-extras-dev
    libeigen3-dev
    libassimp-dev
    libosmesa6-dev
    libspdlog-dev libfmt-dev
    nlohmann-json3-dev
    libpng-dev libgif-dev
    libfreetype-dev fonts-dejavu-core  # render captions (the font is read at run time)
    libgtest-dev libgmock-dev googletest
    libbenchmark-dev
    clang libclang-rt-14-dev
    python3 python3-matplotlib
    python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
    ffmpeg
    sqlite3
    slurmctld slurmd slurm-client munge
    libjs-three  # three.js r111 (build/three.min.js, examples/js/controls/OrbitControls.js), inlined by `unbolt view`
    chromium     # headless, for the browser tests of view.html and report.html (tests/view)
    zlib1g-dev   # the pages' compressed meshes
)

export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${packages[@]}"
echo "install-deps.sh: all ${#packages[@]} packages present"
