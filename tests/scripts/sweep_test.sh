#!/usr/bin/env bash
# tools/sweep on a tiny rig: two materials x two slips, one bed per material, a summary table with a
# row per case, and a second invocation that finds every case done. usage: sweep_test.sh GRIT SRC WORK
set -euo pipefail
grit="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
sweep=("$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311,1308 --slips 0.1,0.4 -j 2
       -o "$work/out" --set "variables.bed_dir=$work/beds" --grit "$grit")
"${sweep[@]}"
[ -f "$work/beds/tiny_gemm1311_s1.h5" ] && [ -f "$work/beds/tiny_gemm1308_s1.h5" ]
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
# Each case's sinkage against the wheel's track is grit's: the sinkage shifted by its result's offset.
/usr/bin/python3 - "$work/out" <<'PY'
import csv, os, sys, h5py
for r in csv.DictReader(open(os.path.join(sys.argv[1], "summary.csv"))):
    with h5py.File(os.path.join(sys.argv[1], r["material"], "slip_%+.4f" % float(r["slip"]), "result.h5"), "r") as f:
        offset = f["summary"].attrs["track_offset_m"]
    assert abs(float(r["track_sinkage_m"]) - (float(r["sinkage_m"]) + offset)) < 1e-12, (r, offset)
print("track sinkage: the sinkage plus each result's track offset")
PY
# Each material's bed as `grit bed` reported it.
[ "$(tail -n +2 "$work/out/beds.csv" | wc -l)" -eq 2 ]
grep -q '^1311,,tiny_gemm1311_s1.h5,' "$work/out/beds.csv"
# ... with the surface's slopes along x and across y (the last two columns).
tr -d '\r' < "$work/out/beds.csv" | grep -qE '^1311,,tiny_gemm1311_s1.h5,([^,]*,){5}[-+0-9.]+,[-+0-9.]+$'
again=$("${sweep[@]}")
echo "$again"
[ "$(echo "$again" | grep -c 'done before')" -eq 4 ]
# A narrower sweep into the same folder keeps the other cases' rows in the table.
"$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311 --slips 0.1 -o "$work/out" \
  --set "variables.bed_dir=$work/beds" --grit "$grit" >/dev/null
[ "$(tail -n +2 "$work/out/summary.csv" | wc -l)" -eq 4 ]
head -2 "$work/out/summary.csv" | tail -1 | grep -q '^1311,0.1,'
echo "narrower sweep keeps all 4 rows"
# A new checkout holds only the committed tables: cases.csv is the record, so a sweep into a folder
# with no results skips the cases it lists, builds no bed for them, and writes the same summary;
# the beds' rows are kept too. A case whose row is deleted runs again.
mkdir -p "$work/fresh"
cp "$work/out/cases.csv" "$work/out/beds.csv" "$work/fresh/"
fresh=("$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311,1308 --slips 0.1,0.4 -o "$work/fresh"
       --set "variables.bed_dir=$work/beds" --grit "$grit")
kept=$("${fresh[@]}")
[ "$(echo "$kept" | grep -c 'done before (kept in cases.csv')" -eq 4 ]
[ ! -e "$work/fresh/1311/bed_log.txt" ] && [ ! -e "$work/fresh/1311/slip_+0.1000/result.h5" ]
cmp <(sort "$work/out/summary.csv") <(sort "$work/fresh/summary.csv")  # the same rows (the order follows the sweep asked for)
cmp "$work/out/beds.csv" "$work/fresh/beds.csv"
grep -v '^1308,0.4,' "$work/fresh/cases.csv" > "$work/fresh/cases.tmp" && mv "$work/fresh/cases.tmp" "$work/fresh/cases.csv"
rerun=$("${fresh[@]}")
[ "$(echo "$rerun" | grep -c 'done before (kept in cases.csv')" -eq 3 ]
[ -f "$work/fresh/1308/slip_+0.4000/result.h5" ] && [ ! -e "$work/fresh/1311/bed_log.txt" ]
/usr/bin/python3 - "$work/out/cases.csv" "$work/fresh/cases.csv" <<'PY'
import csv, sys
own, fresh = ({(r["material"], r["slip"]): r for r in csv.DictReader(open(p))} for p in sys.argv[1:])
assert own.keys() == fresh.keys() and len(own) == 4
for k, r in own.items():
    assert fresh[k]["source"] == "result.h5", (k, fresh[k]["source"])
    # Deterministic: the rerun case gives the same means as the first run of it.
    for q in ["net_traction_N", "gross_traction_N", "sinkage_m", "samples"]:
        assert float(fresh[k][q]) == float(r[q]), (k, q, fresh[k][q], r[q])
print("a folder with only the tables keeps its cases; a deleted row runs again, with the same numbers")
PY
# A case resumed by a grit that did not carry the wall time across the resume (no
# wall_time_last_process_s, a --resume in its log) has no known wall time: NaN, not the last part's.
cp -r "$work/out" "$work/old_resume"
case="$work/old_resume/1311/slip_+0.1000"
echo '$ grit run ... --resume checkpoint.h5' >> "$case/log.txt"
/usr/bin/python3 -c "import h5py, sys; f = h5py.File(sys.argv[1], 'r+'); del f.attrs['wall_time_last_process_s']" \
  "$case/result.h5"
"$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311,1308 --slips 0.1,0.4 -o "$work/old_resume" \
  --set "variables.bed_dir=$work/beds" --grit "$grit" >/dev/null
/usr/bin/python3 - "$work/out/summary.csv" "$work/old_resume/summary.csv" <<'PY'
import csv, math, sys
own, old = ({(r["material"], r["slip"]): r for r in csv.DictReader(open(p))} for p in sys.argv[1:])
for k, r in own.items():
    assert float(r["wall_time_s"]) > 0, (k, r["wall_time_s"])
    assert math.isnan(float(old[k]["wall_time_s"])) == (k == ("1311", "0.1")), (k, old[k]["wall_time_s"])
print("a resume that did not carry the clock has no wall time")
PY
# --window re-averages the finished runs: over the scene's own window it reproduces grit's summary
# exactly; over a narrower one it has fewer records. Its table goes to --table, the runs stay put.
for w in "-0.04,-0.01" "-0.03,-0.01"; do
  "$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311,1308 --slips 0.1,0.4 -o "$work/out" \
    --set "variables.bed_dir=$work/beds" --grit "$grit" "--window=$w" --table "$work/window_$w" >/dev/null
done
/usr/bin/python3 - "$work/out/summary.csv" "$work/window_-0.04,-0.01/summary.csv" "$work/window_-0.03,-0.01/summary.csv" <<'PY'
import csv, sys
own, same, narrow = ({(r["material"], r["slip"]): r for r in csv.DictReader(open(p))} for p in sys.argv[1:])
assert own.keys() == same.keys() == narrow.keys() and len(own) == 4
for k, r in own.items():
    for q in ["net_traction_N", "net_traction_std_N", "gross_traction_N", "sinkage_m", "actual_slip", "samples"]:
        assert float(same[k][q]) == float(r[q]), (k, q, same[k][q], r[q])
    assert 0 < int(narrow[k]["samples"]) < int(r["samples"]), (k, narrow[k]["samples"], r["samples"])
print("re-averaged windows: the scene's own reproduces the summary, a narrower one has fewer records")
PY
# Repeats on two bed seeds: one bed per seed, a row per case in cases.csv, and the summary's mean
# and standard error taken across the seeds.
"$src/tools/sweep" "$src/tests/data/tiny_rig.yaml" --materials 1311 --slips 0.4 --seeds 1,2 -j 2 \
  -o "$work/seeds" --set "variables.bed_dir=$work/beds" --grit "$grit" >/dev/null
[ -f "$work/beds/tiny_gemm1311_s2.h5" ]
/usr/bin/python3 - "$work/seeds" <<'PY'
import csv, os, sys
d = sys.argv[1]
cases = list(csv.DictReader(open(os.path.join(d, "cases.csv"))))
rows = list(csv.DictReader(open(os.path.join(d, "summary.csv"))))
assert sorted(c["bed_seed"] for c in cases) == ["1", "2"], cases
assert len(rows) == 1 and rows[0]["seeds"] == "2", rows
a, b = (float(c["net_traction_N"]) for c in cases)
assert a != b, "two seeds gave the same bed"
assert abs(float(rows[0]["net_traction_N"]) - (a + b) / 2) < 1e-9 * abs(a + b)
assert abs(float(rows[0]["net_traction_sem_N"]) - abs(a - b) / 2) < 1e-9 * abs(a - b)
assert abs(float(rows[0]["wall_time_s"]) - sum(float(c["wall_time_s"]) for c in cases)) < 1e-6
# Each case's simulated time is its result's last record's (s); the seeds' row sums them.
import h5py
for c in cases:
    with h5py.File(os.path.join(d, "1311", "seed_" + c["bed_seed"], "slip_+0.4000", "result.h5"), "r") as f:
        assert float(c["simulated_time_s"]) == float(f["timeseries"]["time"][-1]) > 0, c
assert abs(float(rows[0]["simulated_time_s"]) - sum(float(c["simulated_time_s"]) for c in cases)) < 1e-12
print("seed repeats: mean and standard error across 2 seeds, simulated times summed")
PY
# A scene whose bed file does not depend on the seed cannot be repeated on seeds: a clear error.
sed 's/_s\${bed_seed}//' "$src/tests/data/tiny_rig.yaml" > "$src/tests/data/.tiny_rig_fixed_bed.yaml.tmp"
mv "$src/tests/data/.tiny_rig_fixed_bed.yaml.tmp" "$work/fixed_bed.yaml"
sed -i "s#include: ../../scenes#include: $src/scenes#; s#mesh: ../../meshes#mesh: $src/meshes#" "$work/fixed_bed.yaml"
if "$src/tools/sweep" "$work/fixed_bed.yaml" --materials 1311 --slips 0.4 --seeds 1,2 -o "$work/fixed" \
     --set "variables.bed_dir=$work/beds_fixed" --grit "$grit" > "$work/fixed.txt" 2>&1; then
  echo "a seed sweep of a scene with one bed file should fail"; exit 1
fi
grep -q 'must contain ${bed_seed}' "$work/fixed.txt"
echo "seed sweep of a fixed bed file refused"
