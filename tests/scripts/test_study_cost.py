#!/usr/bin/python3
"""tools/study_cost.py: the simulated time of a case follows the rig's travel, speed, slip and ramp
as the resolved scene gives them, and a case's estimate scales the finished cases' cost per
clump-step by its own size and steps; a variant's --set values change the size and the steps.

usage: test_study_cost.py GRIT"""
import csv
import os
import sys
import tempfile

import numpy as np

import fake_result
from fake_result import TOOLS, check

sys.path.insert(0, TOOLS)
import study_cost  # noqa: E402
from study_tools import tool_module  # noqa: E402

grit = sys.argv[1]
scene = os.path.join(TOOLS, "..", "scenes", "reduced", "rig.yaml")
base = study_cost.rig(grit, scene, [])
size, travel, dt, ramp, speed = base
check(abs(size - 1.2 * 5) < 1e-12 and abs(travel - 0.65) < 1e-12 and dt == 2.07e-5 and ramp == 0.5,
      "the reduced rig's sizes from its scene: %s" % (base,))
check(abs(speed - 0.36493 * 0.26745) < 1e-12, "omega r from the driver and the wheel")
check(abs(study_cost.simulated_time(base, 0.2) - (0.65 / (speed * 0.8) + 0.25)) < 1e-12,
      "travel over speed, plus ramp/2")
sweep = tool_module("sweep")
with tempfile.TemporaryDirectory() as out:
    # One finished case of 1311 at slip 0.2 that took 1000 s, and one of 1706 with no wall time.
    cols = sweep.COLUMNS[:-1]
    row = {c: "1" for c in cols}
    row.update(material="1311", slip="0.2", wall_time_s="1000",
               simulated_time_s=repr(study_cost.simulated_time(base, 0.2)))
    other = dict(row, material="1706", wall_time_s="")
    with open(os.path.join(out, "cases.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, cols + ["seeds", "bed_seed", "source"])
        w.writeheader()
        w.writerow(dict(row, seeds="1", bed_seed="", source="result.h5"))
        w.writerow(dict(other, seeds="1", bed_seed="", source="result.h5"))
    m = study_cost.CostModel(grit, scene, out)
    check(set(m.rate) == {"1311"}, "a case without a wall time does not calibrate")
    check(abs(m.hours("1311", 0.2, []) - 1000 / 3600) < 1e-12, "a finished case's own estimate is its wall time")
    t4 = study_cost.simulated_time(base, 0.4) / study_cost.simulated_time(base, 0.2)
    check(abs(m.hours("1311", 0.4, []) / m.hours("1311", 0.2, []) - t4) < 1e-12, "scales with the simulated time")
    check(abs(m.hours("1308", 0.2, []) - m.hours("1311", 0.2, [])) < 1e-12, "a material not run takes the median")
    # 'deeper' (8 layers) is 8/5 of the clumps; a time step 4x as long is a quarter of the steps.
    deeper = m.hours("1311", 0.2, ["variables.layers=8", "variables.top=0.6"])
    check(abs(deeper / m.hours("1311", 0.2, []) - 8 / 5) < 1e-12, "more layers cost in proportion")
    check(abs(m.hours("1311", 0.2, ["variables.time_step=8.28e-5"]) - 250 / 3600) < 1e-12, "fewer steps cost less")
    # A started case costs what is left of it: a quarter simulated, three quarters to go.
    total = m.simulated(0.2, [])
    check(abs(total - study_cost.simulated_time(base, 0.2)) < 1e-12, "a whole case's simulated time")
    check(abs(m.hours("1311", 0.2, [], 0.25 * total) - 750 / 3600) < 1e-12, "a started case: the rest of it")
    check(m.hours("1311", 0.2, [], 2 * total) == 0.0, "past its end: nothing left")
    # tools/study reads how far a started case is from its result's last record.
    study = tool_module("study")
    case = os.path.join(out, "1311", "slip_+0.2000")
    os.makedirs(case)
    fake_result.write(os.path.join(case, "result.h5"), "running",
                      {"wheel_x": np.linspace(-0.4, -0.1, 4), "time": np.array([0.0, 0.5, 1.0, 1.5])}, (-0.25, 0.25))
    check(study.reached(case) == 1.5 and study.reached(os.path.join(out, "1311", "slip_+0.1000")) is None,
          "a started case's simulated time; none where nothing started")
print("study cost: OK")
