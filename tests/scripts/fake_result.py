"""A synthetic grit result.h5 for the tests of the study's tools: the attributes, time series and
summary those tools read, with the values a test chooses.

write(path, status, series, window): series maps timeseries column -> array (wheel_x and time
among them; any of net_traction, gross_traction, sinkage, slip, vertical_force left out is ones);
window is the summary window's (lo, hi) in m of wheel_x. The summary's means are placeholders: a
tool that must average the series itself cannot pass by reading them.

TOOLS is the tools folder; check(cond, what) ends the test with "FAILED: what" unless cond.
"""
import os
import sys

import h5py
import numpy as np

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")

QUANTITIES = ["net_traction", "gross_traction", "sinkage", "slip", "vertical_force"]


def write(path, status, series, window):
    n = len(series["wheel_x"])
    with h5py.File(path, "w") as f:
        f.attrs["status"] = np.bytes_(status)
        f.attrs["wall_time_s"] = 10.0
        f.attrs["wall_time_last_process_s"] = 10.0
        ts = f.create_group("timeseries")
        for q in ["wheel_x", "time"] + QUANTITIES:
            ts[q] = series.get(q, np.ones(n))
        s = f.create_group("summary")
        s.attrs["window"] = np.bytes_("wheel_x in [%g, %g] m" % window)
        for q in QUANTITIES:
            g = s.create_group(q)
            g.attrs["mean"], g.attrs["std"], g.attrs["samples"] = 1.0, 0.0, n


def check(cond, what):
    if not cond:
        print("FAILED: " + what)
        sys.exit(1)
