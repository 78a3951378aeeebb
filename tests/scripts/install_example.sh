#!/usr/bin/env bash
# grit as a library: install the build to a prefix, build examples/host_wheel against that prefix
# with find_package(grit), run it (a host-owned wheel whose soil force must carry its load), build
# examples/plugin_linear_spring out of tree and run it in the installed grit, run the Python tests
# and examples/host_wheel.py against the installed module, and
# check that no source path is baked into what was installed and that grit as a subproject leaves
# its host's build type alone.
# usage: install_example.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
for f in include/grit/grit.h include/grit/Version.h lib/libgrit.so lib/cmake/grit/gritConfig.cmake \
         lib/cmake/grit/gritConfigVersion.cmake bin/grit share/grit/meshes/rover_wheel.obj; do
  [ -e "$work/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
if grep -l -F "$src" "$work/prefix/bin/grit" "$work/prefix/lib/libgrit.so" "$work/prefix/lib/cmake/grit/"*.cmake; then
  echo "the source path $src is baked into the files above"
  exit 1
fi
# A wrong version is refused by the package's version file.
mkdir -p "$work/wrong"
printf 'cmake_minimum_required(VERSION 3.20)\nproject(wrong LANGUAGES CXX)\nfind_package(grit 9.0 REQUIRED)\n' \
  >"$work/wrong/CMakeLists.txt"
if cmake -S "$work/wrong" -B "$work/wrong/build" -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/wrong.log" 2>&1; then
  echo "find_package(grit 9.0) accepted version $(grep -o 'PACKAGE_VERSION "[^"]*"' "$work/prefix/lib/cmake/grit/gritConfigVersion.cmake")"
  exit 1
fi
cmake -S "$src/examples/host_wheel" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/example.log" 2>&1 || { cat "$work/example.log"; exit 1; }
cmake --build "$work/example" >>"$work/example.log" 2>&1 || { tail -30 "$work/example.log"; exit 1; }
"$work/example/host_wheel" "$work/prefix/share/grit/meshes/rover_wheel.obj" 1.0 | tee "$work/host.txt"
# The wheel's mean soil force over its last 0.5 s against its weight: the host's momentum balance.
balanced() {
  /usr/bin/python3 - "$1" <<'PY'
import sys
ratio = float(next(l for l in open(sys.argv[1]) if l.startswith("load_balance")).split()[1])
if abs(ratio - 1) > 0.05:
    sys.exit(f"{sys.argv[1]}: the soil carries {ratio:.4f} of the wheel's load, expected 1 within 0.05")
PY
}
balanced "$work/host.txt"
# The Python module from the prefix: its tests (tests/python) and the Python host example.
pydir="$work/prefix/lib/python3/dist-packages"
loaded=$(ldd "$pydir"/grit/_grit*.so | awk '/libgrit/ {print $3}')
[ "$(dirname "$(realpath "$loaded")")" = "$(realpath "$work/prefix/lib")" ] ||
  { echo "the installed Python module loads $loaded, not the installed libgrit.so"; exit 1; }
PYTHONPATH="$pydir" GRIT_SOURCE_DIR="$src" /usr/bin/python3 -m pytest -q -p no:cacheprovider "$src/tests/python"
PYTHONPATH="$pydir" /usr/bin/python3 "$src/examples/host_wheel.py" "$work/prefix/share/grit/meshes/rover_wheel.obj" 1.0 |
  tee "$work/host_py.txt"
balanced "$work/host_py.txt"
# A contact-model plugin built out of tree against the installed headers, run by the installed grit:
# the linear oscillator's closed form (tests/scripts/plugin_run.sh).
cmake -S "$src/examples/plugin_linear_spring" -B "$work/plugin" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/plugin.log" 2>&1 || { cat "$work/plugin.log"; exit 1; }
cmake --build "$work/plugin" >>"$work/plugin.log" 2>&1 || { tail -30 "$work/plugin.log"; exit 1; }
if nm -D --undefined-only "$work/plugin/liblinear_spring.so" | grep -i grit; then
  echo "the plugin needs grit symbols from its host"; exit 1
fi
"$src/tests/scripts/plugin_run.sh" "$work/prefix/bin/grit" "$work/plugin/liblinear_spring.so" "$src/tests/scenes" \
  "$work/plugin-run" | tail -1
# Driver plugins built out of tree, run by the installed grit against its built-in drivers.
cmake -S "$src/examples/plugin_slip_driver" -B "$work/driver" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/driver.log" 2>&1 || { cat "$work/driver.log"; exit 1; }
cmake --build "$work/driver" >>"$work/driver.log" 2>&1 || { tail -30 "$work/driver.log"; exit 1; }
"$src/tests/scripts/driver_plugin_run.sh" "$work/prefix/bin/grit" "$work/driver/libslip_driver.so" "$src" \
  "$work/driver-run"
# grit as a subproject: configuring it must not set the host's CMAKE_BUILD_TYPE.
mkdir -p "$work/host"
cat >"$work/host/CMakeLists.txt" <<CM
cmake_minimum_required(VERSION 3.20)
project(host LANGUAGES C CXX)
add_subdirectory("$src" grit EXCLUDE_FROM_ALL)
message(STATUS "host build type: '\${CMAKE_BUILD_TYPE}'")
CM
cmake -S "$work/host" -B "$work/host/build" >"$work/host.log" 2>&1 || { tail -30 "$work/host.log"; exit 1; }
grep -q "host build type: ''" "$work/host.log" || { grep "host build type" "$work/host.log"; exit 1; }
echo "installed, built against, ran; subproject leaves the build type alone"
