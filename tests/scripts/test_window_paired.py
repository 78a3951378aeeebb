#!/usr/bin/python3
"""tools/window_paired on synthetic results: the inner and the wide window are averaged from one run's
records, the change is wide minus inner over |inner|, its uncertainty is at least the spread of that
difference over the cases (and the run's own batch-means figure otherwise), each quantity is judged
against 5 %, fewer than three cases judge nothing, runs that stop short of the wide window or did not
finish are left out, a case whose result is gone keeps its row, and tools/validation_report counts
the verdicts towards the convergence bar."""
import csv
import os
import subprocess
import sys
import tempfile

import numpy as np

import fake_result
from fake_result import check

tools = fake_result.TOOLS
sys.path.insert(0, tools)
import study_stats  # noqa: E402

d = tempfile.mkdtemp(prefix="grit-window-paired-")
x = np.round(np.arange(-0.7, 0.45 + 1e-9, 0.005), 6)  # the longer bin's travel, 5 mm apart
inside = np.abs(x) <= 0.25
outer = (np.abs(x) <= 0.45) & ~inside
n_in, n_out = int(inside.sum()), int(outer.sum())
f = n_out / float(n_in + n_out)
noise = np.random.RandomState(1).normal(0.0, 3.0, len(x))


def fake_case(path, status, xs, net_out, sink_out):
    """Net traction 100 N inside the inner window and net_out in the rest of the wide one, gross 200 N
    with noise (the same in every case), sinkage 10 mm inside and sink_out outside; anything beyond
    the wide window is 1e6."""
    os.makedirs(os.path.dirname(path))
    n = len(xs)
    ins = np.abs(xs) <= 0.25
    out = (np.abs(xs) <= 0.45) & ~ins
    net = np.where(ins, 100.0, np.where(out, net_out, 1e6))
    gross = np.where(ins | out, 200.0 + noise[:n], 1e6)
    sink = np.where(ins, 0.010, np.where(out, sink_out, 1e6))
    fake_result.write(path, status, {"wheel_x": xs, "time": np.linspace(0, 10, n), "net_traction": net,
                                     "gross_traction": gross, "sinkage": sink}, (-0.25, 0.25))


def table_of(folder, cases, *extra):
    """Fake cases ((material, slip) -> (net_out, sink_out)) under folder, the tool run on them, and its
    rows by (material, slip), or the finished process where it failed."""
    for (m, slip), (net_out, sink_out) in cases.items():
        fake_case(os.path.join(folder, m, "slip_%+.4f" % slip, "result.h5"), "finished", x, net_out, sink_out)
    table = os.path.join(folder, "window_paired.csv")
    p = subprocess.run([sys.executable, os.path.join(tools, "window_paired"), "--dir", folder, "-o", table] +
                       list(extra), capture_output=True, text=True)
    if p.returncode != 0:
        return p
    return {(r["material"], r["slip"]): r for r in csv.DictReader(open(table))}


# Three cases whose wide windows move net traction by 0, 0.5 and 1 N (x f) and nothing else.
small = os.path.join(d, "small")
fake_case(os.path.join(small, "1311", "slip_+0.4000", "result.h5"), "finished", x[x <= 0.3], 100, 0.01)  # short
fake_case(os.path.join(small, "1636", "slip_+0.2000", "result.h5"), "running", x, 100, 0.01)
rows = table_of(small, {("1311", 0.2): (100.0, 0.010), ("1706", 0.1): (100.5, 0.010), ("1706", 0.2): (101.0, 0.010)})
check(set(rows) == {("1311", "0.2"), ("1706", "0.1"), ("1706", "0.2")},
      "a run short of the wide window and a running one left out")
r = rows[("1706", "0.2")]
check(int(r["inner_records"]) == n_in and int(r["outer_records"]) == n_out == 80, "records per segment")
check(abs(float(r["net_traction_N_inner"]) - 100) < 1e-12 and
      abs(float(r["net_traction_N_wide"]) - (100 * n_in + 101 * n_out) / (n_in + n_out)) < 1e-9,
      "inner and wide means of the records inside each window only")
check(abs(float(r["net_traction_N_change"]) - f * 0.01) < 1e-12 and float(r["net_traction_N_change_batch_u"]) == 0,
      "wide minus inner over inner; no batch uncertainty in a constant")
floor = study_stats.sample_sd([0.0, 0.5 * f, 1.0 * f])  # N, the spread of wide - inner over the cases
check(abs(float(r["net_traction_N_change_u"]) - floor / 100) < 1e-12, "u at least the spread over the cases")
g_in, g_out = 200.0 + noise[inside], 200.0 + noise[outer]
u = f * (study_stats.batch_sem(list(g_in), 10) ** 2 + study_stats.batch_sem(list(g_out), 10) ** 2) ** 0.5 / g_in.mean()
check(abs(float(r["gross_traction_N_change_u"]) - u) < 1e-12 and u > 0,
      "the same gross traction in every case: no spread, u from the two segments' batch means")
check(all(q["within_5pct"] == "yes" for q in rows.values()), "changes of a few tenths of a per cent are within 5 %")
# Three cases whose wide windows deepen the sinkage by 20-24 % with a small spread: beyond 5 %.
deep = os.path.join(d, "deep")
rows = table_of(deep, {("1311", 0.2): (100.0, 0.0145), ("1706", 0.1): (100.0, 0.015), ("1706", 0.2): (100.0, 0.0155)})
check(abs(float(rows[("1311", "0.2")]["sinkage_m_change"]) - f * 0.45) < 1e-12 and
      all(q["within_5pct"] == "no" for q in rows.values()), "a consistent change of 20 % is beyond 5 %")
# Two cases: no spread to measure, nothing judged.
two = os.path.join(d, "two")
rows = table_of(two, {("1311", 0.2): (100.0, 0.010), ("1706", 0.1): (100.0, 0.010)})
check(all(q["within_5pct"] == "unresolved" for q in rows.values()), "fewer than three cases judge nothing")
# The result gone (a new checkout): its row is kept from the table and judged again with the rest.
os.remove(os.path.join(deep, "1706", "slip_+0.1000", "result.h5"))
rows = table_of(deep, {})
check(("1706", "0.1") in rows and all(q["within_5pct"] == "no" for q in rows.values()),
      "a case without its result keeps its row")
# Bad windows are refused naming the option and the expected form.
p = table_of(os.path.join(d, "bad"), {}, "--wide=-0.2,0.2")
check(p.returncode != 0 and "--wide -0.2,0.2 must contain --inner -0.25,0.25" in p.stderr, "a wide window inside")
p = table_of(os.path.join(d, "bad2"), {}, "--inner", "0.25")
check(p.returncode != 0 and "--inner '0.25': expected LO,HI in m of wheel_x" in p.stderr, "a malformed window")
# The report: the paired table in the convergence section and its count in the summary.
val = os.path.join(d, "val")
os.makedirs(val)
os.rename(os.path.join(small, "window_paired.csv"), os.path.join(val, "window_paired.csv"))
out = os.path.join(d, "validation.md")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", val, "-o", out],
                      stdout=subprocess.DEVNULL)
text = open(out).read()
check("The travel window enlarged alone, paired inside each run of the longer bin" in text and
      "| 1706 | 0.2 | 101, 80 | +0.4 +- 0.2 % | " in text, "the paired table in the report")
check("window enlarged alone (paired inside the longer bin's runs): 3 of 3 cases shown within 5 %, 0 beyond, "
      "0 unresolved; the issue's bar" in text, "the summary counts the paired cases")
# Pooled: f (0 + 0.5 + 1) N over 300 N, +0.22 %, with the spread between cases as its standard error
# (residuals -0.22, 0, +0.22 N: 0.13 % of the 100 N mean).
check("Pooled over the 3 cases as the drift below is" in text and "net traction +0.2 +- 0.1 % (within 5 %)" in text,
      "the pooled change")
print("window_paired: paired means, their uncertainty, verdicts, kept rows and the report: OK")
