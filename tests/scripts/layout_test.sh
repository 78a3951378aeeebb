#!/usr/bin/env bash
# Writes two small results (a drop test and a short wheel run) and reads their HDF5 layout back with
# h5py (check_layout.py). usage: layout_test.sh GRIT SOURCE_DIR WORK_DIR
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work/drop" "$work/wheel" "$work/coarse" "$work/blown" "$work/long"; mkdir -p "$work"
"$grit" run "$src/tests/scenes/chung_ooi_2_al_plane.yaml" -o "$work/drop" --quiet --set output.snapshot_every=100
/usr/bin/python3 "$src/tests/scripts/check_layout.py" "$work/drop/result.h5"
# A given time step beyond the Rayleigh step runs, with a warning naming the scene and the key (its
# sphere leaves at hundreds of m/s, which the speed bound and the energy watch would stop: off here).
warn=$("$grit" run "$src/tests/scenes/chung_ooi_3_restitution.yaml" -o "$work/coarse" --quiet \
  --set solver.time_step=1e-5 --set solver.end_time=1e-4 --set 'expect=[]' --set solver.max_speed=0 --set solver.max_energy_gain=0 2>&1 >/dev/null)
[[ "$warn" == *"chung_ooi_3_restitution.yaml: solver.time_step = 1e-05 s is "*"times the Rayleigh step"* ]] ||
  { echo "no warning for a time step beyond the Rayleigh step: '$warn'"; exit 1; }
# The result names the commit the binary was built from (found at build time, not configure time:
# a build after a commit once kept naming the commit it was configured at).
if head=$(git -C "$src" rev-parse --short=12 HEAD 2>/dev/null); then
  recorded=$(/usr/bin/python3 -c "import h5py, sys; v = h5py.File(sys.argv[1], 'r').attrs['git_commit']; print(v.decode() if isinstance(v, bytes) else v)"              "$work/drop/result.h5")
  [ "${recorded%-dirty}" = "$head" ] || { echo "git_commit is '$recorded', the source tree is at $head"; exit 1; }
fi
"$grit" run "$src/tests/scenes/wheel_rest.yaml" -o "$work/wheel" --quiet --set variables.bed_dir="$work/beds" \
  --set solver.end_time=0.02 --set output.snapshot_every=300 --set 'output.summary={time: [0.01, 0.02]}' --set 'expect=[]'
/usr/bin/python3 "$src/tests/scripts/check_layout.py" "$work/wheel/result.h5" --wheel
"$grit" info "$work/wheel/result.h5"
# `grit track` measures the saved bed as the run did: the same offset, bit for bit. A bed that is not
# there is an input error naming bed.file.
track=$("$grit" track "$src/tests/scenes/wheel_rest.yaml" --set variables.bed_dir="$work/beds" \
  --set 'output.summary={time: [0.01, 0.02]}')
/usr/bin/python3 - "$work/wheel/result.h5" "$track" <<'PY'
import sys, h5py, yaml
t = yaml.safe_load(sys.argv[2])
a = h5py.File(sys.argv[1], "r")["summary"].attrs
if t["track_offset_m"] != a["track_offset_m"] or t["strip_height_m"] != a["track_strip_height_m"]:
    sys.exit("grit track says %s, the run's summary %s" % (t, dict(a)))
print("grit track agrees with the run: offset %.6g m" % t["track_offset_m"])
PY
set +e
msg=$("$grit" track "$src/tests/scenes/wheel_rest.yaml" --set variables.bed_dir="$work/no-beds" 2>&1); rc=$?
set -e
[ $rc -eq 3 ] && [[ "$msg" == *"bed.file"*"does not exist"* ]] || { echo "grit track without its bed: rc $rc, '$msg'"; exit 1; }

# A run that blows up exits 4 ("run failed"), naming the scene and the particle; its result says so.
set +e
msg=$("$grit" run "$src/tests/scenes/jkr_pull_off.yaml" -o "$work/blown" --quiet --set 'gravity=[0,0,1e300]' 2>&1); rc=$?
set -e
[ $rc -eq 4 ] && [[ "$msg" == *"jkr_pull_off.yaml: the state became non-finite"*"particle 0"* ]] ||
  { echo "a blown-up run: rc $rc, '$msg'"; exit 1; }
/usr/bin/python3 -c "import h5py, sys; s = h5py.File(sys.argv[1]).attrs['status']; s = s.decode() if isinstance(s, bytes) else s; sys.exit(0 if s.startswith('failed: ') else 1)" "$work/blown/result.h5" ||
  { echo "a blown-up run's result does not say it failed"; exit 1; }

# A run of more than 1e10 steps (a time step in the wrong unit) warns at its start, naming both keys.
set +e
msg=$(timeout -s TERM 3 "$grit" run "$src/tests/scenes/jkr_pull_off.yaml" -o "$work/long" --quiet --set solver.time_step=1e-15 2>&1)
set -e
[[ "$msg" == *"jkr_pull_off.yaml: solver.end_time = 0.006 s at a time step of 1e-15 s is 6e+12 steps"* ]] ||
  { echo "no warning for a run of 6e12 steps: '$msg'"; exit 1; }

# grit --version names the version and the commit the results record.
ver=$("$grit" --version)
commit=$(/usr/bin/python3 -c "import h5py, sys; v = h5py.File(sys.argv[1], 'r').attrs['git_commit']; print(v.decode() if isinstance(v, bytes) else v)" "$work/drop/result.h5")
[[ "$ver" == "grit "*"(commit $commit)" ]] || { echo "grit --version: '$ver', results record '$commit'"; exit 1; }

# grit check counts the warnings it printed on its summary line.
line=$("$grit" check "$src/tests/scenes/jkr_pull_off.yaml" --set pairs.0.static_friction=50 2>/dev/null | head -1)
[[ "$line" == *"2 expectations; 1 warning)" ]] || { echo "grit check's summary line: '$line'"; exit 1; }
