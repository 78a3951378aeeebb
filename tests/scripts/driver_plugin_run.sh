#!/usr/bin/env bash
# Wheel and joint drivers from a plugin library (examples/plugin_slip_driver, in C) in the shipped
# grit: the tiny rig driven by the library's ramped_slip, and the rover's four axles by its
# ramped_speed, give results bitwise equal to the built-in constant_slip and constant_speed with the
# same settings (the same arithmetic on the same clock).
# usage: driver_plugin_run.sh GRIT PLUGIN_SO SOURCE_DIR WORK_DIR
set -euo pipefail
grit="$1"; plugin="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
beds="$work/beds"
"$grit" run "$src/tests/data/tiny_rig.yaml" -o "$work/rig_builtin" --set variables.bed_dir="$beds" \
  --set "wheel.driver={name: constant_slip, settings: {omega: 3.0, slip: 0.3, ramp_time: 0.05}}" >"$work/log" 2>&1
"$grit" run "$src/tests/data/tiny_rig.yaml" -o "$work/rig_library" --set variables.bed_dir="$beds" \
  --set "wheel.driver={name: ramped_slip, library: $plugin, settings: {omega: 3.0, slip: 0.3, ramp_time: 0.05}}" \
  >>"$work/log" 2>&1
axles=()
for k in 4 5 6 7; do
  axles+=(--set "joints.$k.driver={name: DRIVER, settings: {speed: 3, max_torque: 50, ramp_time: 0.3}}")
done
rover=("$src/tests/scenes/rover_drive_transition.yaml" --set variables.bed_dir="$work/rover_beds"
       --set solver.end_time=0.15 --set expect=[])
"$grit" run "${rover[@]}" -o "$work/rover_builtin" "${axles[@]//DRIVER/constant_speed}" >>"$work/log" 2>&1
"$grit" run "${rover[@]}" -o "$work/rover_library" "${axles[@]//DRIVER/ramped_speed, library: $plugin}" \
  >>"$work/log" 2>&1
/usr/bin/python3 - "$work" <<'PY'
import sys
import h5py
import numpy as np
work = sys.argv[1]
for case in ("rig", "rover"):
    a = h5py.File(f"{work}/{case}_builtin/result.h5", "r")["timeseries"]
    b = h5py.File(f"{work}/{case}_library/result.h5", "r")["timeseries"]
    differ = [k for k in a if not np.array_equal(a[k][()], b[k][()], equal_nan=True)]
    if differ or len(a["time"]) < 10:
        sys.exit(f"{case}: the library's driver differs from the built-in in {differ[:5]} ({len(a['time'])} rows)")
    print(f"{case}: {len(a)} columns x {len(a['time'])} rows bitwise equal")
PY
