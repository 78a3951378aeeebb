#!/usr/bin/python3
"""tools/track_sinkage with a stand-in for grit: the --set values it gives each case (the variant's
overrides, the material's bed step, the bed seed, a derived variant's window on the bed of the runs
it re-averages), the table it writes from `grit track`'s answers (the offset added to each case's
sinkage), the rows of cases whose bed file is gone, which it keeps, and a run's own track sinkage
that disagrees, which stops it. The measure itself is grit's and is tested with grit
(tests/unit/scene/TestTrack.cpp, tests/unit/granular/TestBedFill.cpp)."""
import csv
import json
import os
import subprocess
import sys
import tempfile

import fake_result
from fake_result import check

d = tempfile.mkdtemp(prefix="grit-track-")
beds = os.path.join(d, "beds")
os.makedirs(beds)
log = os.path.join(d, "calls.jsonl")

# The stand-in: `check` names the case's bed (absolute, in beds/) from its variables as the rig does;
# `track` answers a strip height that tells the bed and the window apart, 0.26 m over the bin.
fake = os.path.join(d, "grit")
with open(fake, "w") as f:
    f.write('''#!/usr/bin/python3
import json, os, sys
cmd, sets = sys.argv[1], [sys.argv[k + 1] for k in range(2, len(sys.argv) - 1) if sys.argv[k] == "--set"]
v = {"hi_x": "0.6", "layers": "5", "bed_seed": "1", "window_hi": "0.25"}
v.update(kv.split("=", 1) for kv in sets if kv.startswith("variables."))
v = {k.replace("variables.", ""): x for k, x in v.items()}
name = os.path.join(%r, "reduced_gemm%%s_x%%s_l%%s_s%%s.h5" %% (v["material"], v["hi_x"], v["layers"], v["bed_seed"]))
with open(%r, "a") as f:
    f.write(json.dumps({"cmd": cmd, "sets": sets}) + "\\n")
if cmd == "check":
    print("bed:\\n  file: %%s" %% name)
else:
    strip = 0.26 + 0.001 * int(v["bed_seed"]) + (0.0005 if v["window_hi"] == "0.45" else 0.0)
    print("bed_file: %%s\\nstrip_height_m: %%.9g\\nbin_height_m: 0.26\\ntrack_offset_m: %%.9g" %% (name, strip, strip - 0.26))
''' % (beds, log))
os.chmod(fake, 0o755)
for name in ["reduced_gemm1311_x0.6_l5_s1.h5", "reduced_gemm1311_x0.6_l5_s2.h5", "reduced_gemm1301_x0.6_l5_s1.h5",
             "reduced_gemm1311_x0.9_l5_s1.h5"]:
    open(os.path.join(beds, name), "w").close()

ledger = os.path.join(d, "cases.csv")
with open(ledger, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["variant", "material", "slip", "sinkage_m", "bed_seed", "track_sinkage_m"])
    w.writerow(["base", "1311", "0.2", "0.015", "", repr(0.015 + 0.001)])  # grit measured it too, and agrees
    w.writerow(["base", "1311", "0.2", "0.014", "2", "nan"])  # the base rig on seed 2's bed, by an older grit
    w.writerow(["dt4_s2", "1311", "0.2", "0.016", "", ""])  # dt4 on seed 2's base bed
    w.writerow(["base", "1301", "0.2", "0.02", "", ""])     # built at its own bed step
    w.writerow(["window", "1311", "0.2", "0.017", "", ""])  # the longer bin's bed, a wider window
    w.writerow(["deeper", "1311", "0.2", "0.018", "", ""])  # a bed of its own, not here
    w.writerow(["base", "1311", "0.2", "0.019", "3", ""])   # seed 3's bed is not here
table = os.path.join(d, "track.csv")
header = ["variant", "material", "bed_seed", "slip", "bed_file", "surface_height_m", "track_height_m",
          "track_offset_m", "sinkage_m", "track_sinkage_m"]
with open(table, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(header)
    w.writerow(["base", "1311", "3", "0.2", "reduced_gemm1311_x0.6_l5_s3.h5", "0.26", "0.261", "0.001", "0.019", "0.02"])
    w.writerow(["base", "1311", "", "0.2", "stale", "0", "0", "0", "0", "0"])  # recomputed, not kept
subprocess.check_call([sys.executable, os.path.join(fake_result.TOOLS, "track_sinkage"), "--ledger", ledger,
                       "--grit", fake, "-o", table], stdout=subprocess.DEVNULL)

rows = {(r["variant"], r["material"], r["bed_seed"]): r for r in csv.DictReader(open(table))}
check(list(csv.reader(open(table)))[0] == header, "the table's header")
check(set(rows) == {("base", "1311", ""), ("base", "1311", "2"), ("dt4_s2", "1311", ""), ("base", "1301", ""),
                    ("window", "1311", ""), ("base", "1311", "3")}, "cases in the table: %s" % sorted(rows))


def offset_and_sinkage(key):
    r = rows[key]
    return round(float(r["track_offset_m"]), 9), round(float(r["track_sinkage_m"]), 9), r["bed_file"]


check(offset_and_sinkage(("base", "1311", "")) == (0.001, 0.016, "reduced_gemm1311_x0.6_l5_s1.h5"), "base, seed 1")
check(offset_and_sinkage(("base", "1311", "2")) == (0.002, 0.016, "reduced_gemm1311_x0.6_l5_s2.h5"), "base, seed 2")
check(offset_and_sinkage(("dt4_s2", "1311", "")) == (0.002, 0.018, "reduced_gemm1311_x0.6_l5_s2.h5"),
      "dt4 on seed 2's base bed")
check(offset_and_sinkage(("base", "1301", "")) == (0.001, 0.021, "reduced_gemm1301_x0.6_l5_s1.h5"), "1301")
check(offset_and_sinkage(("window", "1311", "")) == (0.0015, 0.0185, "reduced_gemm1311_x0.9_l5_s1.h5"),
      "'window': the longer bin's bed over +-0.45 m")
check(rows[("base", "1311", "3")]["track_sinkage_m"] == "0.02", "a case whose bed is gone keeps its row")
b = rows[("base", "1311", "")]
check(abs(float(b["track_height_m"]) - float(b["surface_height_m"]) - float(b["track_offset_m"])) < 2e-6,
      "offset = track - bin")

calls = [json.loads(x) for x in open(log)]
tracks = [c["sets"] for c in calls if c["cmd"] == "track"]
check(all("variables.bed_step=0.1" in s for s in tracks if "variables.material=1301" in s)
      and not any("variables.bed_step=0.1" in s for s in tracks if "variables.material=1311" in s),
      "1301's bed is asked for at its own bed step")
window = [s for s in tracks if "variables.window_hi=0.45" in s]
check(len(window) == 1 and "variables.hi_x=0.9" in window[0] and "variables.window_lo=-0.45" in window[0],
      "'window' asks for the longer bin over its own window: %s" % window)
check(len(tracks) == 5, "one `grit track` per case's --set values, only where its bed is here: %d" % len(tracks))
# A run whose own track sinkage differs from the one asked for here was resolved otherwise than this
# tool resolves it: an error naming the case, and the table is left as it was.
rows_before = open(table).read()
with open(ledger, "a", newline="") as f:
    csv.writer(f).writerow(["base", "1311", "0.4", "0.02", "", "0.5"])
p = subprocess.run([sys.executable, os.path.join(fake_result.TOOLS, "track_sinkage"), "--ledger", ledger,
                    "--grit", fake, "-o", table], capture_output=True, text=True)
check(p.returncode != 0 and "1311 at slip 0.4" in p.stderr and "0.5" in p.stderr,
      "a run's own track sinkage that disagrees is an error: rc %d, %r" % (p.returncode, p.stderr))
check(open(table).read() == rows_before, "the table is left as it was")
print("track sinkage: OK")
