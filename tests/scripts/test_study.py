#!/usr/bin/python3
"""tools/study: its steps name the case folders their tools write (so --list counts what is finished
and a rerun skips it), their command lines parse with their tools' own parsers, and a step name it
does not know is refused by name."""
import os
import subprocess
import sys
import tempfile

import h5py

import fake_result  # tests/scripts, beside this file

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")


def check(ok, what):
    if not ok:
        sys.exit("FAILED: " + what)


def fake_case(path, status):
    os.makedirs(path, exist_ok=True)
    with h5py.File(os.path.join(path, "result.h5"), "w") as f:
        f.attrs["status"] = status


with tempfile.TemporaryDirectory() as out:
    # The base rig's other beds are seed folders of OUT/base (tools/convergence runs them by --seeds).
    fake_case(os.path.join(out, "base", "1311", "seed_2", "slip_+0.2000"), "finished")
    fake_case(os.path.join(out, "base", "1311", "seed_3", "slip_+0.2000"), "running")  # not finished
    fake_case(os.path.join(out, "dt4_s3", "1311", "slip_+0.2000"), "finished")
    fake_case(os.path.join(out, "base", "1706", "slip_-0.0590"), "finished")
    fake_case(os.path.join(out, "base", "1706", "slip_+0.5480"), "finished")
    fake_case(os.path.join(out, "longer", "1311", "slip_+0.1000"), "finished")
    # --ledger '': the committed record of this checkout's study stays out of the test's folder.
    text = subprocess.check_output([os.path.join(tools, "study"), "--list", "-o", out, "--ledger", ""]).decode()
    rows = {line.split()[0]: line.split()[1:4] for line in text.splitlines()}
    check(rows["scatter"] == ["1", "of", "4"], "scatter (1311 and 1706): seed2 of 1311 finished, seed3 running: " + text)
    check(rows["dt4"] == ["1", "of", "3"], "dt4 on seeds 1-3 counts dt4, dt4_s2, dt4_s3: " + text)
    check(rows["s1706"] == ["2", "of", "10"], "the paper's slips, -0.059 and 0.548 in the base folder: " + text)
    check(rows["m1706"] == ["0", "of", "1"], "slip 0.2 of 1706 not run: " + text)
    # 'window' is derived from 'longer' and has no folder of its own: 2 materials x 4 slips.
    check(rows["longer"] == ["1", "of", "8"], "longer and its derived window: " + text)
    r = subprocess.run([os.path.join(tools, "study"), "--only", "nosuch", "-o", out], capture_output=True)
    check(r.returncode != 0 and b"unknown step 'nosuch'" in r.stderr, "an unknown step is refused by name")
# Two steps never run on one case at once: with 1311's slip sweep running, 1311 at slip 0.2 and the
# convergence base cases (1311 and 1706 at 0.1 and 0.4) wait, and the next clear step goes instead.
sys.path.insert(0, tools)  # the study's shared modules (study_tools, ...), as for the script itself
import study_tools  # noqa: E402
study = study_tools.tool_module("study")
steps = {s[0]: s for s in study.STEPS}
todo = [steps[n] for n in ["m1311", "c1311", "m1706", "deeper"]]
check(study.next_clear("/o", todo, [steps["s1311"]]) is steps["m1706"], "the first step clear of s1311")
check(study.next_clear("/o", todo[:2], [steps["s1311"]]) is None, "nothing clear: wait")
check(study.next_clear("/o", todo, []) is steps["m1311"], "nothing running: the first step")
# Every step's real command line parses with its tool's own parser, and asks for the cases the step
# counts: the paper's slips start with "-0.059", which argparse takes for an option unless the value
# is joined to its flag (a study once skipped its slip sweeps for that).
for name, step in steps.items():
    cmd = study.command("/o", step)
    tool = study.tool_module(os.path.basename(cmd[0]))
    try:
        a = tool.parser().parse_args(cmd[1:])
    except SystemExit:
        check(False, "step %s: its tool refuses its command line %s" % (name, cmd))
    slips = [float(x) for x in study.arg(step[3], "--slips").split(",")]
    check([float(x) for x in a.slips.split(",")] == slips and a.materials == study.arg(step[3], "--materials"),
          "step %s: its tool reads the step's slips and materials: %s" % (name, cmd))
check([float(x) for x in study.arg(steps["s1311"][3], "--slips").split(",")][0] == -0.059,
      "the slip sweeps start at the paper's -5.9 %")
# The scheduler end to end, with each step's tool replaced by a script that leaves its cases
# finished: every step asked for runs once, s1301 (which holds m1301's case) after m1301, and the
# tables are refreshed after each step.
with tempfile.TemporaryDirectory() as out:
    maker = ("import h5py, os, sys\n"
             "for c in sys.argv[1:]:\n"
             "    os.makedirs(c, exist_ok=True)\n"
             "    h5py.File(os.path.join(c, 'result.h5'), 'w').attrs['status'] = b'finished'\n")
    started, refreshed = [], []

    def fake_command(o, step):
        started.append(step[0])
        return [sys.executable, "-c", maker] + study.case_dirs(o, step)

    study.command = fake_command
    every = sorted(set(c for n in ("m1301", "m1636", "s1301") for c in study.case_dirs(out, steps[n])))
    # Each refresh notes how many of the steps' cases were finished when it ran.
    study.refresh = lambda o, report, ledger: refreshed.append(sum(map(study.finished, every)))
    sys.argv = ["study", "--only", "s1301,m1301,m1636", "-j", "2", "-o", out, "--ledger", ""]
    study.main()
    check(started[:2] == ["m1301", "m1636"] and started[2] == "s1301" and len(started) == 3,
          "steps in the study's order, s1301 after m1301: %s" % started)
    # m1301 and m1636 run at once and may end between the same two polls, which share one refresh.
    check(2 <= len(refreshed) <= 3 and refreshed[-1] == len(every) and refreshed == sorted(refreshed),
          "tables refreshed as steps end, the last with every case: %s" % refreshed)
    check(all(study.finished(c) for n in ("m1301", "m1636", "s1301") for c in study.case_dirs(out, steps[n])),
          "every case of the steps finished")
# A new checkout has no out/study: the committed ledger gives each variant folder its cases.csv back,
# its cases count as finished (and tools/sweep skips them), the folder's summary is made from the
# kept rows, and the ledger written back holds the same rows.
import csv  # noqa: E402
sweep = study.tool_module("sweep")
with tempfile.TemporaryDirectory() as tmp:
    out, val = os.path.join(tmp, "out"), os.path.join(tmp, "val")
    os.makedirs(val)
    study.VAL, ledger = val, os.path.join(val, "cases_reduced.csv")
    header = ["variant"] + sweep.COLUMNS + ["bed_seed", "source"]

    def ledger_row(variant, mat, slip, seed, net):
        r = dict.fromkeys(header, "")
        r.update(variant=variant, material=mat, slip=slip, bed_seed=seed, net_traction_N=net, samples="619",
                 seeds="1", source="test")
        return r

    rows = [ledger_row("base", "1311", "0.2", "", "170.0"), ledger_row("base", "1311", "0.2", "2", "150.0"),
            ledger_row("dt4", "1311", "0.2", "", "160.0")]
    with open(ledger, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header)
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(val, "beds_reduced.csv"), "w") as f:
        f.write("material,bed_seed,file\n1311,,bed.h5\n")
    study.restore(out, ledger)
    check(study.finished(os.path.join(out, "base", "1311", "slip_+0.2000")), "seed 1's kept case is finished")
    check(study.finished(os.path.join(out, "base", "1311", "seed_2", "slip_+0.2000")), "seed 2's kept case too")
    check(not study.finished(os.path.join(out, "base", "1311", "seed_3", "slip_+0.2000")), "seed 3 was never run")
    check(study.finished(os.path.join(out, "dt4", "1311", "slip_+0.2000")), "a variant folder's kept case")
    check(not study.finished(os.path.join(out, "dt4", "1311", "slip_+0.4000")), "another slip was never run")
    summary = list(csv.DictReader(open(os.path.join(out, "base", "summary.csv"))))
    check(len(summary) == 1 and summary[0]["seeds"] == "2" and float(summary[0]["net_traction_N"]) == 160.0,
          "the base summary averages the two kept seeds: %s" % summary)
    check(open(os.path.join(out, "base", "beds.csv")).read().endswith("1311,,bed.h5\n"), "the beds' table restored")
    study.restore(out, ledger)  # a second restore adds nothing
    check(len(list(csv.DictReader(open(os.path.join(out, "base", "cases.csv"))))) == 2, "no row restored twice")
    os.remove(ledger)
    study.write_ledger(out, ledger)
    back = list(csv.DictReader(open(ledger)))
    check([(r["variant"], r["bed_seed"], float(r["net_traction_N"]), r["source"]) for r in back] ==
          [("base", "", 170.0, "test"), ("base", "2", 150.0, "test"), ("dt4", "", 160.0, "test")],
          "the ledger written back holds every folder's rows, sorted: %s" % back)
# A derived variant's table ('window', the runs of 'longer' over +-0.45 m) is made from the results
# on disk at every refresh, so its rows reach the ledger before those results can be lost.
import numpy as np  # noqa: E402
with tempfile.TemporaryDirectory() as out:
    case = os.path.join(out, "longer", "1311", "slip_+0.2000")
    os.makedirs(case)
    x = np.linspace(-0.6, 0.6, 121)
    net = np.where(np.abs(x) <= 0.25 + 1e-9, 100.0, 130.0)
    fake_result.write(os.path.join(case, "result.h5"), "finished",
                      {"wheel_x": x, "time": np.linspace(0, 12, 121), "net_traction": net}, (-0.25, 0.25))
    study.derive_tables(out)
    rows = list(csv.DictReader(open(os.path.join(out, "window", "cases.csv"))))
    inside = net[(x >= -0.45) & (x <= 0.45)]  # tools/sweep's rule: lo <= wheel_x <= hi
    check(len(rows) == 1 and abs(float(rows[0]["net_traction_N"]) - inside.mean()) < 1e-9 and
          int(rows[0]["samples"]) == len(inside), "the window variant re-averages longer's run: %s" % rows)
    check(sweep.WINDOW is None, "the sweep module's window is put back")
    check(not os.path.exists(os.path.join(out, "longer", "cases.csv")), "the runs' own table is not touched")
# The committed sweep table is kept in (material, slip) order, slips by value, whichever sweep wrote.
with tempfile.TemporaryDirectory() as out:
    table = os.path.join(out, "sweep_reduced.csv")
    with open(table, "w") as f:
        f.write("\n".join(["material,slip,net_traction_N", "1706,0.2,1", "1311,0.458,2", "1311,-0.059,3", "1311,0.1,4",
                           "1311,0.05,5", "1311,-0.1,6"]) + "\n")
    study.sort_sweep_table(table)
    check(open(table).read().split() == ["material,slip,net_traction_N", "1311,-0.1,6", "1311,-0.059,3", "1311,0.05,5",
                                         "1311,0.1,4", "1311,0.458,2", "1706,0.2,1"],
          "sweep table sorted: " + open(table).read())
print("study: all checks passed")
