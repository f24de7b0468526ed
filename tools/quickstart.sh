#!/usr/bin/env bash
# Fresh Debian 12 machine -> planned, verified extraction: installs the packages (as root, or through sudo
# when run as a user), builds unbolt into ./build (the CLI, the tests and the Python package in
# build/python), checks the Python the plots need, and runs the main job on a built-in scenario.
# Usage: bash tools/quickstart.sh   (UNBOLT_SCENARIO=NAME for another scenario than cross-pin)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "$(id -u)" -eq 0 ]; then
    bash tools/install-deps.sh
elif command -v sudo >/dev/null 2>&1; then
    echo "quickstart.sh: installing the Debian packages needs root: running tools/install-deps.sh through sudo"
    sudo bash tools/install-deps.sh
else
    echo "quickstart.sh: installing the Debian packages needs root, and you are $(id -un) without sudo;" \
        "run this script as root (bash tools/quickstart.sh), or install sudo, or have root run tools/install-deps.sh first" >&2
    exit 2
fi

# The plots (tools/plots/*.py, bench's success-rate plot) and the Python package run on Debian's
# /usr/bin/python3 with Debian's python3-matplotlib and python3-numpy, whatever `python3` is first on PATH.
python="${UNBOLT_QUICKSTART_PYTHON:-/usr/bin/python3}"  # (overridden by python/tests/test_quickstart.py only)
if ! "$python" -c "import matplotlib, numpy" 2>/dev/null; then
    echo "quickstart.sh: $python cannot import matplotlib and numpy, which the plots and the Python package" \
        "need; install Debian's python3, python3-matplotlib and python3-numpy (tools/install-deps.sh does)" >&2
    exit 2
fi
echo "quickstart.sh: plots and Python package on $python ($("$python" --version 2>&1))"

cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2

scenario="${UNBOLT_SCENARIO:-cross-pin}"
echo
echo "== unbolt plan --scenario $scenario =="
./build/tools/unbolt plan --scenario "$scenario" --planner mabrrt --time-limit 60 --seed 1 --replay --render \
    --out "out/$scenario"
