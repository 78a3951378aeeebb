#!/usr/bin/python3
"""tools/r2.py against hand-checkable cases: a curve through the reference points gives R^2 = 1, a
flat curve at the reference mean gives 0, and points outside the simulated range are left out."""
import csv
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
tool = os.path.join(here, "..", "..", "tools", "r2.py")
d = tempfile.mkdtemp(prefix="grit-r2-")
cols = ["material", "slip", "net_traction_N", "net_traction_std_N", "gross_traction_N", "gross_traction_std_N",
        "sinkage_m", "sinkage_std_m", "actual_slip", "actual_slip_std", "vertical_force_N", "samples", "wall_time_s"]
with open(os.path.join(d, "summary.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for s in [0.0, 0.5, 1.0]:
        # A: y = 100 slip exactly (net and gross), sinkage 2 x that; B: flat at the reference mean.
        w.writerow(["A", s, 100 * s, 0, 100 * s, 0, 200 * s, 0, s, 0, 980, 10, 1])
        w.writerow(["B", s, 50, 0, 50, 0, 100, 0, s, 0, 980, 10, 1])
with open(os.path.join(d, "ref.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["slip", "net_traction_N", "gross_traction_N", "sinkage_m"])
    for s in [0.25, 0.75]:
        w.writerow([s, 100 * s, 100 * s, 200 * s])
    w.writerow([1.5, 999, 999, 999])  # outside the simulated range: left out
subprocess.check_call([sys.executable, tool, os.path.join(d, "summary.csv"), os.path.join(d, "ref.csv"),
                       "-o", os.path.join(d, "r2")])
rows = {r["material"]: r for r in csv.DictReader(open(os.path.join(d, "r2.csv")))}
for q in ["net_traction_N", "gross_traction_N", "sinkage_m"]:
    assert abs(float(rows["A"][q]) - 1.0) < 1e-12, rows["A"]
    assert abs(float(rows["B"][q]) - 0.0) < 1e-12, rows["B"]
assert rows["A"]["reference_points_used"] == "2", rows["A"]
assert os.path.exists(os.path.join(d, "r2.md"))
print("r2.py: R^2 = 1 for an exact curve, 0 for the mean, out-of-range points left out")
