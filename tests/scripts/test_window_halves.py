#!/usr/bin/python3
"""tools/window_halves on synthetic results: each half of a case's summary window is averaged on its
own, the change is second minus first over the window's mean, unfinished cases are left out, and
tools/validation_report pools the changes with their standard error."""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

import fake_result
from fake_result import check

tools = fake_result.TOOLS
d = tempfile.mkdtemp(prefix="grit-halves-")


def fake_case(path, status, net_first, net_second):
    """A result whose window is wheel_x in [-0.2, 0.2] m, with records outside it that must not count."""
    os.makedirs(os.path.dirname(path))
    x = np.linspace(-0.3, 0.3, 61)  # 0.01 m apart: 20 records in [-0.2, 0), 21 in [0, 0.2]
    net = np.where(x < 0, net_first, net_second)
    net[np.abs(x) > 0.2 + 1e-9] = 1e6
    fake_result.write(path, status, {"wheel_x": x, "time": np.linspace(0, 6, 61), "net_traction": net,
                                     "gross_traction": np.full(61, 200.0), "sinkage": 0.01 + 0.001 * x},
                      (-0.2, 0.2))


base = os.path.join(d, "base")
fake_case(os.path.join(base, "1311", "slip_+0.2000", "result.h5"), "finished", 100.0, 110.0)
fake_case(os.path.join(base, "1311", "seed_2", "slip_+0.2000", "result.h5"), "finished", 100.0, 96.0)
fake_case(os.path.join(base, "1706", "slip_+0.2000", "result.h5"), "running", 1.0, 2.0)
val = os.path.join(d, "val")
os.makedirs(val)
table = os.path.join(val, "window_halves.csv")
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
rows = {r["bed_seed"]: r for r in csv.DictReader(open(table))}
check(set(rows) == {"", "2"}, "the unfinished case is left out")
r = rows[""]
whole = (20 * 100.0 + 21 * 110.0) / 41
check(abs(float(r["net_traction_N_first"]) - 100) < 1e-12 and abs(float(r["net_traction_N_second"]) - 110) < 1e-12,
      "halves averaged inside the window only")
check(abs(float(r["net_traction_N_change"]) - 10 / whole) < 1e-12, "change over the window's mean")
check(abs(float(r["gross_traction_N_change"])) < 1e-12, "a constant does not drift")
check(float(r["sinkage_m_change"]) > 0, "a rising sinkage drifts up")
# The report pools them as a ratio: summed changes (+10 N, -4 N) over summed window means.
out = os.path.join(d, "validation.md")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", out],
                      stdout=subprocess.DEVNULL)
text = open(out).read()
w = [whole, (20 * 100.0 + 21 * 96.0) / 41]
check(abs(float(rows["2"]["net_traction_N_window"]) - w[1]) < 1e-12, "window mean column")
ratio = 6.0 / sum(w)
se = (((10 - ratio * w[0]) ** 2 + (-4 - ratio * w[1]) ** 2) / 2) ** 0.5 / (sum(w) / 2)
check("summed over 2 cases" in text and ("net traction %+.1f +- %.1f %%" % (100 * ratio, 100 * se)) in text,
      "pooled net traction")
check("gross traction +0.0 +- 0.0 %" in text, "pooled gross traction")
check("No mean is shown to drift by more than 5 %, nor yet" in text, "verdict: unresolved")
# A case whose mean is near zero (gross traction near zero slip) has a huge ratio of its own but
# weighs by its mean in the pool: gross 1 N -> 3 N about a 2 N mean beside the two 200 N cases.
fake_case(os.path.join(base, "1311", "slip_-0.0590", "result.h5"), "finished", 100.0, 100.0)
with h5py.File(os.path.join(base, "1311", "slip_-0.0590", "result.h5"), "a") as f:
    del f["timeseries/gross_traction"]
    f["timeseries/gross_traction"] = np.where(f["timeseries/wheel_x"][()] < 0, 1.0, 3.0)
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
near = [r for r in csv.DictReader(open(table)) if r["slip"] == "-0.059"][0]
check(float(near["gross_traction_N_change"]) > 0.9, "its own ratio is near 100 %")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", out],
                      stdout=subprocess.DEVNULL)
gw = (20 * 1.0 + 21 * 3.0) / 41
check(("gross traction %+.1f" % (100 * 2.0 / (400 + gw))) in open(out).read(), "pooled by its mean")
# Split by slip: below 0.2 (the -0.059 case and two more whose net traction rises 100 -> 130 N) and
# from 0.2 up (the two cases above), each pooled on its own.
for slip in ["+0.0500", "+0.1000"]:
    fake_case(os.path.join(base, "1311", "slip_" + slip, "result.h5"), "finished", 100.0, 130.0)
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", out],
                      stdout=subprocess.DEVNULL)
text = open(out).read()
low = [r for r in csv.DictReader(open(table)) if float(r["slip"]) < 0.2]
rise = sum(float(r["net_traction_N_second"]) - float(r["net_traction_N_first"]) for r in low)
check(len(low) == 3 and abs(rise - 60) < 1e-9, "the low-slip group's net traction rises 60 N in all")
ratio = rise / sum(abs(float(r["net_traction_N_window"])) for r in low)
check(("below slip 0.2, 3 cases: net traction %+.1f" % (100 * ratio)) in text and "from slip 0.2 up, 2 cases" in text,
      "drift pooled by slip group")
for slip in ["+0.0500", "+0.1000"]:
    shutil.rmtree(os.path.join(base, "1311", "slip_" + slip))
os.remove(table)
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
# A case whose result.h5 is gone (a new checkout holds only the committed table) keeps its row; the
# cases still on disk are computed again, and a row of the table that no case computes stays too.
before = {(r["material"], r["bed_seed"], r["slip"]): r for r in csv.DictReader(open(table))}
shutil.rmtree(os.path.join(base, "1311", "seed_2"))
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
after = {(r["material"], r["bed_seed"], r["slip"]): r for r in csv.DictReader(open(table))}
check(after == before and ("1311", "2", "0.2") in after, "the row of a case no longer on disk is kept unchanged")
os.remove(table)
subprocess.check_call([sys.executable, os.path.join(tools, "window_halves"), "--dir", base, "-o", table],
                      stdout=subprocess.DEVNULL)
check(("1311", "2", "0.2") not in {(r["material"], r["bed_seed"], r["slip"]) for r in csv.DictReader(open(table))},
      "without a table there is nothing to keep: only the cases on disk")
os.remove(table)
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", out],
                      stdout=subprocess.DEVNULL)
check("Not measured yet: `tools/window_halves`" in open(out).read(), "missing table reported")
print("window halves: OK")
