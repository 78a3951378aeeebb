"""tools/plot_vehicle.py on synthetic results: one with local sinkage (NaN while a wheel is off the
bed, as grit writes it), one from before grit wrote it, and one with no wheels, which is refused
naming the file."""
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fake_result import TOOLS, check  # noqa: E402

PLOT = os.path.join(TOOLS, "plot_vehicle.py")


def result(path, wheels, local):
    t = np.linspace(0, 2, 201)
    with h5py.File(path, "w") as f:
        ts = f.create_group("timeseries")
        ts["time"] = t
        ts["body_chassis_x"] = 0.3 * t
        for k, w in enumerate(wheels):
            ts["body_%s_soil_fz" % w] = 50 + 10 * np.sin(t + k)
            ts["body_%s_sinkage" % w] = 0.01 + 0.002 * np.sin(3 * t + k)
            ts["body_%s_slip" % w] = 0.2 + 0.0 * t
            if local:
                ts["body_%s_local_sinkage" % w] = np.where(t < 0.5, np.nan, 0.012 + 0.002 * np.cos(3 * t))


def plot(path):
    out = path[:-3] + ".png"
    r = subprocess.run([sys.executable, PLOT, path, "-o", out], capture_output=True, text=True)
    return r, out


with tempfile.TemporaryDirectory() as d:
    for name, local in (("local.h5", True), ("older.h5", False)):
        p = os.path.join(d, name)
        result(p, ["wheel_fl", "wheel_rl"], local)
        r, out = plot(p)
        check(r.returncode == 0, "%s: exit %d: %s" % (name, r.returncode, r.stderr[-300:]))
        check(os.path.exists(out) and os.path.getsize(out) > 10000, "%s: no figure at %s" % (name, out))
    p = os.path.join(d, "none.h5")
    result(p, [], False)
    r, _ = plot(p)
    check(r.returncode != 0 and "none.h5 has no wheel slip columns" in r.stderr,
          "a result without wheels: exit %d, '%s'" % (r.returncode, r.stderr.strip()[-200:]))
print("ok: plot_vehicle.py draws results with and without local sinkage and refuses one without wheels")
