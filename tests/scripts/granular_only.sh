#!/usr/bin/env bash
# The granular engine, its contact models and their tests configure, build and pass with the rigid
# side off and Bullet, assimp, HDF5 and yaml-cpp made unfindable: the engine needs none of them.
# usage: granular_only.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1
work=$2
rm -rf "$work"
cmake -S "$src" -B "$work" -DCMAKE_BUILD_TYPE=Release -DGRIT_WITH_RIGID=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_Bullet=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_HDF5=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON >"$work.log" 2>&1 ||
  { cat "$work.log"; exit 1; }
cmake --build "$work" --target grit_granular_tests >>"$work.log" 2>&1 || { tail -40 "$work.log"; exit 1; }
"$work/tests/grit_granular_tests" | tail -2
