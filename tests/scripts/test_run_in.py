#!/usr/bin/python3
"""tools/run_in and tools/plot_run_in.py on synthetic results: each case's series is averaged over
bins of the wheel's x aligned on multiples of the bin width, the first record (the wheel at rest)
is left out, unfinished cases are left out, every sweep folder is a variant, the rows of a case whose
result.h5 is gone are kept, and the figure is drawn."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

import fake_result
from fake_result import check

tools = fake_result.TOOLS
d = tempfile.mkdtemp(prefix="grit-run-in-")


def fake_case(path, status, sinkage):
    """Records every 0.01 m from x = -0.3 m (the first one 1e6, as a wheel at rest must not count) to
    +0.2 m; summary window [-0.2, 0.2] m; sinkage(x) as given, net traction 100 + 100 x N."""
    os.makedirs(os.path.dirname(path))
    x = np.round(np.linspace(-0.3, 0.2, 51), 12)
    s = sinkage(x)
    s[0] = 1e6
    fake_result.write(path, status, {"wheel_x": x, "time": np.linspace(0, 5, 51), "sinkage": s,
                                     "net_traction": 100 + 100 * x}, (-0.2, 0.2))
    open(os.path.join(os.path.dirname(os.path.dirname(path)), "..", "cases.csv"), "a").close()


out = os.path.join(d, "study")
fake_case(os.path.join(out, "base", "1311", "slip_+0.2000", "result.h5"), "finished", lambda x: 0.01 + 0.01 * x)
fake_case(os.path.join(out, "base", "1311", "slip_+0.1000", "result.h5"), "running", lambda x: 0 * x)
fake_case(os.path.join(out, "longer", "1706", "slip_+0.2000", "result.h5"), "finished", lambda x: 0.02 + 0 * x)
os.makedirs(os.path.join(out, "not_a_sweep", "1311", "slip_+0.2000"))  # no cases.csv: not read
table = os.path.join(d, "run_in.csv")
subprocess.check_call([sys.executable, os.path.join(tools, "run_in"), "--out", out, "--bin", "0.1", "-o", table],
                      stdout=subprocess.DEVNULL)
rows = list(csv.DictReader(open(table)))
check({(r["variant"], r["material"], r["slip"]) for r in rows} == {("base", "1311", "0.2"), ("longer", "1706", "0.2")},
      "finished cases of every sweep folder, each folder a variant; the running case left out")
base = [r for r in rows if r["variant"] == "base"]
check([float(r["x_lo"]) for r in base] == [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2], "bins on multiples of the width")
# Bin [-0.3, -0.2): records at -0.29 ... -0.21 (the one at -0.3 is the wheel at rest); [0.1, 0.2):
# 0.10 ... 0.19; [0.2, 0.3): the last record alone.
check([int(r["records"]) for r in base] == [9, 10, 10, 10, 10, 1], "records per bin, the first one left out")
check(abs(float(base[0]["sinkage_m"]) - (0.01 + 0.01 * -0.25)) < 1e-9, "mean of the records in a bin")
check(abs(float(base[3]["net_traction_N"]) - (100 + 100 * 0.045)) < 1e-6, "net traction binned too")
check(all(r["window_lo"] == "-0.2" and r["window_hi"] == "0.2" for r in rows), "the case's summary window")
png = os.path.join(d, "run_in.png")
subprocess.check_call([sys.executable, os.path.join(tools, "plot_run_in.py"), table, "-o", png],
                      stdout=subprocess.DEVNULL)
check(os.path.getsize(png) > 1000, "figure written")
bad = subprocess.run([sys.executable, os.path.join(tools, "plot_run_in.py"), table, "-o", png, "--variant", "deeper"],
                     capture_output=True, text=True)
check(bad.returncode != 0 and "no cases of variant 'deeper'" in bad.stderr, "a variant without cases is an error")
bad = subprocess.run([sys.executable, os.path.join(tools, "run_in"), "--out", out, "--bin", "0", "-o", table],
                     capture_output=True, text=True)
check(bad.returncode != 0 and "--bin" in bad.stderr, "a bin width of zero is an error")
# A case whose result.h5 is gone (a new checkout) keeps its rows; the others are computed again.
before = open(table).read()
shutil.rmtree(os.path.join(out, "longer", "1706"))
subprocess.check_call([sys.executable, os.path.join(tools, "run_in"), "--out", out, "--bin", "0.1", "-o", table],
                      stdout=subprocess.DEVNULL)
check(open(table).read() == before, "the rows of a case no longer on disk are kept unchanged")
os.remove(table)
subprocess.check_call([sys.executable, os.path.join(tools, "run_in"), "--out", out, "--bin", "0.1", "-o", table],
                      stdout=subprocess.DEVNULL)
check({r["variant"] for r in csv.DictReader(open(table))} == {"base"}, "without a table, only the cases on disk")
# The report's paragraph: two slips of 1311 (one bed) with the same shape of sinkage, 1706 (another
# material's bed, same seed) with the opposite one; net traction rises alike in all; gross traction
# is constant (no correlation to take).
out2 = os.path.join(d, "study2")
fake_case(os.path.join(out2, "base", "1311", "slip_+0.2000", "result.h5"), "finished", lambda x: 0.01 + 0.01 * x)
fake_case(os.path.join(out2, "base", "1311", "slip_+0.1000", "result.h5"), "finished", lambda x: 0.02 + 0.02 * x)
fake_case(os.path.join(out2, "base", "1706", "slip_+0.2000", "result.h5"), "finished", lambda x: 0.01 - 0.01 * x)
val = os.path.join(d, "val")
os.makedirs(val)
table = os.path.join(val, "run_in_reduced.csv")
subprocess.check_call([sys.executable, os.path.join(tools, "run_in"), "--out", out2, "--bin", "0.05", "-o", table],
                      stdout=subprocess.DEVNULL)
report = os.path.join(d, "validation.md")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", report],
                      stdout=subprocess.DEVNULL)
text = open(report).read()
check("3 cases of the reduced rig, means over 5.0 cm" in text, "cases and bin width")
check("net traction 1.00 (1 pairs) on one bed, 1.00 (2 pairs) on beds of other materials packed from the same seed"
      in text, "net traction profiles alike everywhere")
check("sinkage 1.00 (1 pairs) on one bed, -1.00 (2 pairs) on beds of other materials" in text,
      "sinkage alike on one bed, opposite on the other")
check("gross traction no pairs" in text, "a constant profile has no correlation")
# The last bin before the window, [-0.25, -0.2), against the window's bins' mean, per case.
rel = []
for case in {(r["material"], r["slip"]) for r in csv.DictReader(open(table))}:
    bins = [r for r in csv.DictReader(open(table)) if (r["material"], r["slip"]) == case]
    last = [float(r["sinkage_m"]) for r in bins if r["x_lo"] == "-0.25"][0]
    inside = [float(r["sinkage_m"]) for r in bins if -0.2 - 1e-9 <= float(r["x_lo"]) and float(r["x_hi"]) <= 0.2 + 1e-9]
    rel.append(last / (sum(inside) / len(inside)) - 1)
check(("by %+.1f %% on average (3 cases)" % (100 * sum(rel) / 3)) in text, "sinkage before the window")
check(os.path.exists(os.path.join(val, "run_in_reduced.png")), "the report draws the figure")
shutil.rmtree(d)
print("run in: OK")
