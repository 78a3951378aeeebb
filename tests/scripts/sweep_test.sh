#!/usr/bin/env bash
# tools/sweep on a tiny rig: two materials x two slips, one bed per material, a summary table with a
# row per case, and a second invocation that finds every case done. usage: sweep_test.sh GRIT SRC WORK
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
sweep=("$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311,1308 --slips 0.1,0.4 -j 2
       -o "$work/out" --set "variables.bed_dir=$work/beds" --grit "$grit")
"${sweep[@]}"
[ -f "$work/beds/tiny_gemm1311.h5" ] && [ -f "$work/beds/tiny_gemm1308.h5" ]
/usr/bin/python3 - "$work/out/summary.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 4, rows
assert {(r["material"], float(r["slip"])) for r in rows} == {("1311", 0.1), ("1311", 0.4), ("1308", 0.1), ("1308", 0.4)}
import math
for r in rows:
    assert abs(float(r["vertical_force_N"])) > 0 and int(r["samples"]) > 0, r
    for q in ["net_traction_sem_N", "gross_traction_sem_N", "sinkage_sem_m"]:
        v = float(r[q])  # standard error of the window mean (NaN for windows under 20 records)
        assert math.isnan(v) or v >= 0, (q, r)
        assert int(r["samples"]) < 40 or not math.isnan(v), (q, r)
print("sweep table: 4 cases")
PY
again=$("${sweep[@]}")
echo "$again"
[ "$(echo "$again" | grep -c 'done before')" -eq 4 ]
# A narrower sweep into the same folder keeps the other cases' rows in the table.
"$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311 --slips 0.1 -o "$work/out" \
  --set "variables.bed_dir=$work/beds" --grit "$grit" >/dev/null
[ "$(tail -n +2 "$work/out/summary.csv" | wc -l)" -eq 4 ]
head -2 "$work/out/summary.csv" | tail -1 | grep -q '^1311,0.1,'
echo "narrower sweep keeps all 4 rows"
