#!/usr/bin/env bash
# The shipped `grit` loads a contact-model plugin library named by a scene (contact_model.library)
# and runs with it: the example plugin's linear spring F = k delta (examples/plugin_linear_spring, in C)
# on the aluminium drop of chung_ooi_2_al_plane.yaml must give the linear oscillator's closed form,
# contact time pi sqrt(m/k) and peak force v sqrt(k m), within 1 %.
# usage: plugin_run.sh GRIT PLUGIN_SO SCENE_DIR WORK_DIR
set -euo pipefail
grit="$1"; plugin="$2"; scenes="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
read -r k tc fmax < <(/usr/bin/python3 -c "
import math
m = 2699 * 4 / 3 * math.pi * 0.1**3   # kg: the scene's sphere
k = 4.4627e8                          # N/m
print(k, math.pi * math.sqrt(m / k), 0.2 * math.sqrt(k * m))")
"$grit" run "$scenes/chung_ooi_2_al_plane.yaml" -o "$work/out" \
  --set "contact_model={name: linear_spring, library: $plugin, settings: {stiffness: $k}}" \
  --set "expect=[{name: contact time, quantity: wall_floor_fz, stat: duration, value: $tc, tolerance: 0.01},
                 {name: peak force, quantity: wall_floor_fz, stat: min, value: -$fmax, tolerance: 0.01}]"
echo "grit loaded $plugin: contact time and peak force of k = $k N/m within 1 %"
