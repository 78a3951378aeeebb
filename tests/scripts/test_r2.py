#!/usr/bin/python3
"""tools/r2.py against hand-checkable cases: a curve through the reference points gives R^2 = 1, a
flat curve at the reference mean gives 0, points outside the simulated range and empty cells are left
out, and a malformed reference is refused naming its file, line and column. tools/plot_traction.py
draws the same reference CSV."""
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
assert rows["A"]["net_traction_N_points_used"] == "2", rows["A"]
assert os.path.exists(os.path.join(d, "r2.md"))

# Sinkage measured at three slips only, one of them off curve A: an empty cell leaves that point out
# of sinkage alone. Curve A: sinkage 200 slip; reference sinkage 0, 40, 200 at slips 0, 0.25, 0.75
# (A's 0, 50, 150): mean 80, total 6400 + 1600 + 14400 = 22400, residual 100 + 2500 = 2600.
with open(os.path.join(d, "ref_gaps.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["slip", "net_traction_N", "gross_traction_N", "sinkage_m"])
    w.writerow([0.0, 0.0, 0.0, 0.0])
    w.writerow([0.25, 25, 25, 40])
    w.writerow([0.5, 50, 50, ""])
    w.writerow([0.75, 75, 75, 200])
subprocess.check_call([sys.executable, tool, os.path.join(d, "summary.csv"), os.path.join(d, "ref_gaps.csv"),
                       "-o", os.path.join(d, "r2_gaps")], stdout=subprocess.DEVNULL)
rows = {r["material"]: r for r in csv.DictReader(open(os.path.join(d, "r2_gaps.csv")))}
assert abs(float(rows["A"]["net_traction_N"]) - 1.0) < 1e-12, rows["A"]
assert abs(float(rows["A"]["sinkage_m"]) - (1 - 2600 / 22400)) < 1e-12, rows["A"]
assert rows["A"]["net_traction_N_points_used"] == "4" and rows["A"]["sinkage_m_points_used"] == "3", rows["A"]

# Malformed references: refused with the file, the line (or the missing column) and the expected form.
bad = {"letters.csv": "slip,net_traction_N,gross_traction_N,sinkage_m\n0.1,12,20,0.01\n0.2,abc,30,0.02\n",
       "column.csv": "slip,net_traction,gross_traction_N,sinkage_m\n0.1,12,20,0.01\n",
       "noslip.csv": "slip,net_traction_N,gross_traction_N,sinkage_m\n,12,20,0.01\n",
       "empty.csv": "slip,net_traction_N,gross_traction_N,sinkage_m\n"}
expect = {"letters.csv": ["line 3", "column net_traction_N", "'abc'", "finite number"],
          "column.csv": ["missing column(s) net_traction_N", "slip,net_traction_N,gross_traction_N,sinkage_m"],
          "noslip.csv": ["line 2", "column slip", "finite number"],
          "empty.csv": ["no data rows"]}
for name, text in bad.items():
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    p = subprocess.run([sys.executable, tool, os.path.join(d, "summary.csv"), path, "-o", os.path.join(d, "x")],
                       capture_output=True, text=True)
    assert p.returncode != 0 and "Traceback" not in p.stderr, (name, p.stderr)
    assert p.stderr.startswith(path), (name, p.stderr)
    for word in expect[name]:
        assert word in p.stderr, (name, word, p.stderr)

# The plot tool reads the same CSV, gaps included, and refuses the same malformed file.
plot = os.path.join(here, "..", "..", "tools", "plot_traction.py")
png = os.path.join(d, "plot.png")
subprocess.check_call([sys.executable, plot, os.path.join(d, "summary.csv"), "--reference",
                       os.path.join(d, "ref_gaps.csv"), "-o", png], stdout=subprocess.DEVNULL)
assert os.path.getsize(png) > 1000
p = subprocess.run([sys.executable, plot, os.path.join(d, "summary.csv"), "--reference",
                    os.path.join(d, "letters.csv"), "-o", png], capture_output=True, text=True)
assert p.returncode != 0 and "line 3" in p.stderr and "Traceback" not in p.stderr, p.stderr
# --best 2: per panel the two best-matching materials, best first, with their R^2 (as the paper's
# Fig. 9), and on how many of the reference's points (2 of 3: one lies beyond the sweep). A third
# material C runs against the reference (100 - 100 slip): R^2 well below B's 0.
with open(os.path.join(d, "summary3.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for r in csv.reader(open(os.path.join(d, "summary.csv"))):
        if r[0] != "material":
            w.writerow(r)
    for s in [0.0, 0.5, 1.0]:
        w.writerow(["C", s, 100 - 100 * s, 0, 100 - 100 * s, 0, 200 - 200 * s, 0, s, 0, 980, 10, 1])
p = subprocess.run([sys.executable, plot, os.path.join(d, "summary3.csv"), "--reference", os.path.join(d, "ref.csv"),
                    "--best", "2", "-o", png], capture_output=True, text=True, check=True)
for q in ["net_traction_N", "gross_traction_N", "sinkage_m"]:
    assert "best %s: A (R^2 1.000 on 2 of 3 points), B (R^2 0.000 on 2 of 3 points)\n" % q in p.stdout, p.stdout
p = subprocess.run([sys.executable, plot, os.path.join(d, "summary3.csv"), "--reference", os.path.join(d, "ref.csv"),
                    "--best", "5", "--materials", "B,C", "-o", png], capture_output=True, text=True, check=True)
assert "best net_traction_N: B (R^2 0.000 on 2 of 3 points), C (R^2 -" in p.stdout, p.stdout  # only among --materials
p = subprocess.run([sys.executable, plot, os.path.join(d, "summary3.csv"), "--best", "2", "-o", png],
                   capture_output=True, text=True)
assert p.returncode != 0 and "--best N needs --reference" in p.stderr, p.stderr
print("r2.py: R^2 = 1 for an exact curve, 0 for the mean, out-of-range points and empty cells left out, "
      "malformed references refused; plot_traction.py draws the same reference and its best matches")
