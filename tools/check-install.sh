#!/usr/bin/env bash
# Checks unbolt as an installed library and as a Debian package (issue 19); .ci/run runs it after the build.
#   tools/check-install.sh [--build DIR] [--deb] [--apt-install]
# 1. cmake --install DIR into a temporary prefix; the files are where the README says; bin/unbolt --version
#    prints the root project's version; its `bench --slurm` merge job plots with the installed scripts.
# 2. examples/ (a client of unbolt::planners alone) configured against that prefix with Bullet, assimp,
#    spdlog, nlohmann-json, libpng and pkg-config hidden from find_package, built (its compile and link lines
#    must name neither Bullet nor assimp, nor must its binary load them) and run: it must solve.
# 3. tests/install (a client of every component, unbolt::sequence included) configured, built and run against the same prefix.
# --deb: cpack -G DEB in DIR; every shared library the unbolt binary links must come from a Debian package
#    that unbolt_*.deb declares in Depends (dpkg-deb -I), and the package holds /usr/bin/unbolt and the plots.
# --apt-install (root; implies --deb): apt-get install both packages, run /usr/bin/unbolt --version, plan a
#    built-in scenario with it (must solve, result.json names the version), build and run examples/ against
#    /usr/lib/cmake/unbolt, then remove the packages.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build deb=0 apt=0
while [ $# -gt 0 ]; do
    case "$1" in
        --build) build="$2"; shift 2 ;;
        --deb) deb=1; shift ;;
        --apt-install) deb=1 apt=1; shift ;;
        -h|--help) awk 'NR > 1 && /^#/ {sub(/^# ?/, ""); print; next} NR > 1 {exit}' "$0"; exit 0 ;;
        *) echo "check-install.sh: unknown option \"$1\" (see --help)" >&2; exit 2 ;;
    esac
done
[ -f "$build/CMakeCache.txt" ] || { echo "check-install.sh: $build is not a configured build folder (--build DIR)" >&2; exit 2; }
build=$(cd "$build" && pwd)
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
fail() { echo "check-install.sh: FAILED: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
t0=$SECONDS

echo "-- cmake --install $build --prefix $prefix"
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
for f in bin/unbolt bin/unbolt-figure-data share/unbolt/plots/success_rate.py lib/cmake/unbolt/unbolt-config.cmake \
         lib/cmake/unbolt/unbolt-config-version.cmake lib/libunbolt_planners.a include/unbolt/planners/MabRrt.h \
         lib/libunbolt_registry.a include/unbolt/registry/ConfigurePlanner.h \
         lib/libunbolt_sequence.a include/unbolt/sequence/SequencePlanner.h \
         include/unbolt/core/Problem.h include/unbolt/Version.h; do
    [ -e "$prefix/$f" ] || fail "cmake --install did not install $f"
done
[ ! -e "$prefix/include/unbolt/core/BulletShapes.h" ] || fail "the private core/BulletShapes.h was installed"
[ ! -e "$prefix/include/unbolt/sequence/detail/Engine.h" ] || fail "the private sequence/detail/Engine.h was installed"
[ -x "$prefix/share/unbolt/plots/success_rate.py" ] || fail "the plot scripts are not executable"
got=$("$prefix/bin/unbolt" --version)
[ "$got" = "unbolt $version" ] || fail "installed unbolt --version printed \"$got\", expected \"unbolt $version\""
echo "   installed $(grep -c '^-- Installing' "$tmp/install.log") files; $got"
# The Slurm merge job of an installed unbolt plots with the installed scripts (not the source tree's).
"$prefix/bin/unbolt" bench --scenarios socket --planners mabrrt --runs 1 --time-limit 1 --out "$tmp/slurm" \
    --slurm --dry-run > /dev/null || fail "installed unbolt bench --slurm --dry-run"
grep -q "$prefix/share/unbolt/plots/success_rate.py" "$tmp/slurm/slurm/merge.sbatch" \
    || fail "the merge job of an installed unbolt does not use $prefix/share/unbolt/plots"

echo "-- examples/: unbolt::planners alone, without Bullet, assimp, spdlog, nlohmann-json, libpng, pkg-config"
hidden=()
for p in assimp spdlog nlohmann_json PNG PkgConfig Threads; do hidden+=("-DCMAKE_DISABLE_FIND_PACKAGE_$p=ON"); done
cmake -S examples -B "$tmp/example" --no-warn-unused-cli -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release "${hidden[@]}" \
    > "$tmp/example-configure.log" || { cat "$tmp/example-configure.log"; fail "examples/ does not configure"; }
cmake --build "$tmp/example" -j2 > "$tmp/example-build.log" || { cat "$tmp/example-build.log"; fail "examples/ does not build"; }
if grep -il "bullet\|assimp\|HACD" "$tmp/example/CMakeFiles/slot_escape.dir/flags.make" \
        "$tmp/example/CMakeFiles/slot_escape.dir/link.txt"; then
    fail "the compile or link line of a unbolt::planners client names Bullet or assimp"
fi
if ldd "$tmp/example/slot_escape" | grep -i "bullet\|assimp\|HACD"; then
    fail "a unbolt::planners client loads Bullet or assimp"
fi
"$tmp/example/slot_escape" || fail "examples/slot_escape did not solve"

echo "-- tests/install: every component (planners core assets sim baselines registry sequence)"
cmake -S tests/install -B "$tmp/all" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
    > "$tmp/all-configure.log" || { cat "$tmp/all-configure.log"; fail "tests/install does not configure"; }
cmake --build "$tmp/all" -j2 > "$tmp/all-build.log" || { cat "$tmp/all-build.log"; fail "tests/install does not build"; }
"$tmp/all/all_components" || fail "tests/install/all_components failed"
echo "   install checks: $((SECONDS - t0)) s"

[ "$deb" = 1 ] || exit 0
t1=$SECONDS
echo "-- cpack -G DEB in $build"
rm -f "$build"/unbolt_*.deb "$build"/unbolt-dev_*.deb
(cd "$build" && cpack -G DEB > "$tmp/cpack.log") || { cat "$tmp/cpack.log"; fail "cpack -G DEB"; }
debs=("$build"/unbolt_*.deb)
[ -f "${debs[0]}" ] || fail "cpack wrote no unbolt_*.deb"
[ -f "$(echo "$build"/unbolt-dev_*.deb)" ] || fail "cpack wrote no unbolt-dev_*.deb"
deb_file=${debs[0]}
dpkg-deb -I "$deb_file"
[ "$(dpkg-deb -f "$deb_file" Version)" = "$version-1" ] || fail "the package's version is not $version-1"
depends=$(dpkg-deb -f "$deb_file" Depends)
dpkg-deb -c "$deb_file" > "$tmp/deb.txt"
dpkg-deb -c "$build"/unbolt-dev_*.deb > "$tmp/deb-dev.txt"
grep -q ' ./usr/bin/unbolt$' "$tmp/deb.txt" || fail "the package does not hold /usr/bin/unbolt"
grep -q ' ./usr/share/unbolt/plots/success_rate.py$' "$tmp/deb.txt" || fail "the package holds no plot scripts"
grep -q ' ./usr/lib/cmake/unbolt/unbolt-config.cmake$' "$tmp/deb-dev.txt" || fail "unbolt-dev holds no CMake package"
dpkg-deb -f "$build"/unbolt-dev_*.deb Depends | grep -q 'libompl-dev' || fail "unbolt-dev does not depend on libompl-dev"
# Each shared library the binary links directly (NEEDED) -> its Debian package, which Depends must name.
missing=()
ldd "$build/tools/unbolt" > "$tmp/ldd.txt"
for soname in $(objdump -p "$build/tools/unbolt" | awk '$1 == "NEEDED" {print $2}'); do
    # "libX.so.N => /path (addr)", or "/path/ld-linux-x86-64.so.2 (addr)" for the dynamic loader.
    lib=$(awk -v s="$soname" '$1 == s && $2 == "=>" {print $3; exit} {n = split($1, p, "/"); if (n > 1 && p[n] == s) {print $1; exit}}' "$tmp/ldd.txt")
    [ -n "$lib" ] || fail "ldd does not resolve $soname"
    pkg=$(dpkg -S "$(readlink -f "$lib")" 2>/dev/null | head -1 | cut -d: -f1) || true
    [ -n "$pkg" ] || pkg=$(dpkg -S "$lib" 2>/dev/null | head -1 | cut -d: -f1) || true
    [ -n "$pkg" ] || fail "no Debian package holds $lib"
    # The package itself or a virtual package it provides (libspdlog1.10 provides libspdlog1.10-fmt9).
    names=$(echo "$pkg, $(dpkg-query -W -f='${Provides}' "$pkg")" | tr ',' '\n' | sed 's/^ *//; s/ .*//' | grep .)
    echo "$depends" | tr ',|' '\n\n' | sed 's/^ *//; s/ .*//' | grep -qxF "$names" || missing+=("$pkg ($lib)")
done
[ ${#missing[@]} -eq 0 ] || fail "Depends of $(basename "$deb_file") lacks: ${missing[*]}"
echo "   Depends names the package of each of the $(objdump -p "$build/tools/unbolt" | grep -c NEEDED) libraries unbolt links; .deb checks: $((SECONDS - t1)) s"

[ "$apt" = 1 ] || exit 0
t2=$SECONDS
[ "$(id -u)" -eq 0 ] || fail "--apt-install needs root"
dev_file=$(echo "$build"/unbolt-dev_*.deb)
echo "-- apt-get install $deb_file $dev_file"
for p in unbolt unbolt-dev; do
    dpkg -s $p > /dev/null 2>&1 && fail "a package $p is installed already; remove it first"
done
DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$deb_file" "$dev_file" > "$tmp/apt.log" \
    || { cat "$tmp/apt.log"; fail "apt-get install"; }
trap 'DEBIAN_FRONTEND=noninteractive apt-get remove -y -q unbolt unbolt-dev > /dev/null; rm -rf "$tmp"' EXIT
[ "$(command -v unbolt)" = /usr/bin/unbolt ] || fail "unbolt on PATH is $(command -v unbolt), not /usr/bin/unbolt"
got=$(unbolt --version)
[ "$got" = "unbolt $version" ] || fail "/usr/bin/unbolt --version printed \"$got\""
(cd "$tmp" && unbolt plan --scenario socket --planner mabrrt --time-limit 60 --seed 1 --out plan) \
    || fail "/usr/bin/unbolt plan --scenario socket did not solve"
grep -q "\"version\": *\"$version\"" "$tmp/plan/result.json" || fail "result.json does not record version $version"
# unbolt-dev: examples/ finds the package in /usr without any prefix path.
cmake -S examples -B "$tmp/example-usr" -DCMAKE_BUILD_TYPE=Release > "$tmp/example-usr.log" \
    && cmake --build "$tmp/example-usr" -j2 >> "$tmp/example-usr.log" \
    || { cat "$tmp/example-usr.log"; fail "examples/ does not build against unbolt-dev in /usr"; }
grep -q "unbolt_DIR:PATH=/usr/lib/cmake/unbolt" "$tmp/example-usr/CMakeCache.txt" \
    || fail "examples/ did not use /usr/lib/cmake/unbolt"
"$tmp/example-usr/slot_escape" || fail "examples/slot_escape against unbolt-dev did not solve"
echo "   /usr/bin/unbolt plans, examples/ builds against unbolt-dev; apt install checks: $((SECONDS - t2)) s"
