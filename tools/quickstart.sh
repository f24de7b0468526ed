#!/usr/bin/env bash
# Fresh Debian 12 machine -> planned, verified extraction: installs the packages (needs root), builds
# unbolt into ./build, and runs the main job on a built-in scenario.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "$(id -u)" -eq 0 ]; then
    bash tools/install-deps.sh
else
    sudo bash tools/install-deps.sh
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2

scenario="${UNBOLT_SCENARIO:-cross-pin}"
echo
echo "== unbolt plan --scenario $scenario =="
./build/tools/unbolt plan --scenario "$scenario" --planner mabrrt --time-limit 60 --seed 1 --replay --render \
    --out "out/$scenario"
