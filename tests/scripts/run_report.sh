#!/usr/bin/env bash
# What grit says about a run before and while it runs: `grit check` gives the particles, the
# resolved time step and the Rayleigh fraction the run then reports in its result; a run whose
# stderr is not a terminal prints its start line and a plain progress line every --progress-every s.
# usage: run_report.sh GRIT SOURCE_DIR WORK_DIR
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
rig=("$src/tests/data/tiny_rig.yaml" --set variables.bed_dir="$work/beds")
"$grit" check "${rig[@]}" >"$work/check_before.txt"
"$grit" run "${rig[@]}" -o "$work/run" --progress-every 0.1 2>"$work/stderr.txt" >/dev/null
"$grit" check "${rig[@]}" >"$work/check_after.txt"
"$grit" run "${rig[@]}" -o "$work/quiet" --quiet 2>"$work/quiet.txt" >/dev/null
/usr/bin/python3 - "$work" <<'PY'
import re
import sys
import h5py

work = sys.argv[1]
def run_line(path):
    line = next(l for l in open(path) if l.startswith("# run:"))
    m = re.match(r"# run: (\d+) particles \((\d+) spheres(, [^)]*)?\), time step (\S+) s \((\S+) of the Rayleigh", line)
    if not m:
        sys.exit(f"{path}: unexpected line {line!r}")
    return int(m[1]), float(m[4]), float(m[5]), line
f = h5py.File(f"{work}/run/result.h5", "r")
clumps = int(f["snapshots"][sorted(f["snapshots"])[0]].attrs["clumps"])
dt, fraction = float(f.attrs["time_step_s"]), float(f.attrs["rayleigh_fraction"])
n, cdt, cfrac, line = run_line(f"{work}/check_after.txt")
if "from its file" not in line or n != clumps or abs(cdt / dt - 1) > 1e-3 or abs(cfrac / fraction - 1) > 1e-2:
    sys.exit(f"grit check said {line!r}; the run had {clumps} particles, dt {dt} s, fraction {fraction}")
n0, dt0, _, line0 = run_line(f"{work}/check_before.txt")
# Before the bed exists: every lattice site over the layers and blocks, an upper bound.
if "when built" not in line0 or not clumps <= n0 <= 3 * clumps or abs(dt0 / dt - 1) > 0.05:
    sys.exit(f"before the bed: {line0!r}; the run had {clumps} particles and dt {dt} s")
err = open(f"{work}/stderr.txt").read()
# The bed's settling reports plain progress too; the run's lines give its time, speed and ETA.
progress = [l for l in err.splitlines() if l.startswith("grit: progress: t = ")]
start = [l for l in err.splitlines() if re.match(rf"grit: {clumps} particles \(\d+ spheres\), time step", l)]
if len(progress) < 2 or not all("steps/s" in l and "ETA" in l for l in progress) or len(start) != 1:
    sys.exit(f"stderr (not a terminal) had {len(progress)} progress lines and {len(start)} start lines:\n{err}")
if "progress" in open(f"{work}/quiet.txt").read():
    sys.exit("--quiet printed progress")
print(f"check: {n} particles, dt {cdt} s as the run; {len(progress)} plain progress lines")
PY
