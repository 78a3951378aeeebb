#!/usr/bin/env bash
# grit summarize against the run's own summary and against numpy (and tools/study_stats.py's batch
# means) over another window; bad windows and non-results refused with exit 3.
# usage: summarize_test.sh GRIT SOURCE_DIR WORK_DIR
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
"$grit" run "$src/tests/data/tiny_rig.yaml" --set variables.bed_dir="$work/beds" -o "$work/run" --quiet >/dev/null 2>&1
"$grit" summarize "$work/run/result.h5" >"$work/own.tsv"
"$grit" summarize "$work/run/result.h5" --window time 0.01 0.05 >"$work/time.tsv"
set +e
"$grit" summarize "$work/run/result.h5" --window nosuch 0 1 2>"$work/bad.txt"; bad=$?
"$grit" summarize "$work/beds/tiny_gemm1311_s1.h5" 2>"$work/notresult.txt"; notresult=$?
set -e
[ "$bad" = 3 ] && grep -q "nosuch: no such timeseries column" "$work/bad.txt" || { echo "bad window: exit $bad"; cat "$work/bad.txt"; exit 1; }
[ "$notresult" = 3 ] && grep -q "not a grit result" "$work/notresult.txt" || { echo "a bed: exit $notresult"; exit 1; }
/usr/bin/python3 - "$work" "$src/tools" <<'PY'
import csv, math, sys
import h5py
import numpy as np
work = sys.argv[1]
sys.path.insert(0, sys.argv[2])
import study_stats

def table(path):
    lines = [l for l in open(path) if not l.startswith("#")]
    return {r["quantity"]: r for r in csv.DictReader(lines, delimiter="\t")}

f = h5py.File(f"{work}/run/result.h5", "r")
own = table(f"{work}/own.tsv")
for q in ("net_traction", "gross_traction", "sinkage", "slip"):
    g = f["summary"][q].attrs
    r = own[q]
    for k in ("mean", "std", "sem"):
        a, b = float(r[k]), float(g[k])
        if not (a == b or (math.isnan(a) and math.isnan(b))):
            sys.exit(f"{q} {k}: summarize {a}, the run's summary {b}")
    if int(r["samples"]) != int(g["samples"]) or r["unit"] != g["units"]:
        sys.exit(f"{q}: samples or unit differ: {r} against {dict(g)}")
ts = f["timeseries"]
t = ts["time"][()]
rows = (t >= 0.01) & (t <= 0.05)
mine = table(f"{work}/time.tsv")
for q in ("net_traction", "vertical_force", "wheel_z"):
    v = ts[q][()][rows]
    want = (v.mean(), v.std(), study_stats.batch_sem(list(v), 10), len(v))
    got = (float(mine[q]["mean"]), float(mine[q]["std"]), float(mine[q]["sem"]), int(mine[q]["samples"]))
    if got[3] != want[3] or any(abs(x - y) > 1e-9 * (abs(y) + 1e-12) for x, y in zip(got[:3], want[:3])):
        sys.exit(f"{q} over time 0.01-0.05 s: summarize {got}, numpy {want}")
print(f"summarize: the run's summary reproduced; {int(rows.sum())} records over time 0.01-0.05 s as numpy")
PY
