#!/usr/bin/python3
"""tools/track_sinkage on synthetic beds: a clump's two spheres where its orientation puts them, the
upper envelope's mean against the area under one sphere's cap worked by hand, and the table: the
strip's offset added to each case's sinkage, each variant's own bed, bin and window, and the rows of
cases whose bed file is gone kept."""
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

import fake_result
from fake_result import check

sys.path.insert(0, fake_result.TOOLS)
import study_tools  # noqa: E402

ts = study_tools.tool_module("track_sinkage")
rig = ts.rig_settings()
d = tempfile.mkdtemp(prefix="grit-track-")


def write_bed(path, positions, orientations, scales):
    with h5py.File(path, "w") as f:
        g = f.create_group("bed")
        g["position"] = np.asarray(positions, dtype=float)
        g["orientation"] = np.asarray(orientations, dtype=float)
        g["scale"] = np.asarray(scales, dtype=float)
        g.attrs["surface_height_m"] = 0.0


# One clump turned 90 degrees about z, (w, x, y, z) = (cos 45, 0, 0, sin 45): its chain lies along y,
# the spheres (2 - 0.3747) 9.5 mm apart, scaled by 1.2.
one = os.path.join(d, "one.h5")
c, s = math.cos(math.pi / 4), math.sin(math.pi / 4)
write_bed(one, [[0.1, 0.0, 0.2]], [[c, 0, 0, s]], [1.2])
centres, radii = ts.spheres(one, rig)
half = 0.5 * (2 - 0.3747) * 0.0095 * 1.2
check(np.allclose(sorted(centres[:, 1]), [-half, half], atol=1e-12) and np.allclose(centres[:, 0], 0.1)
      and np.allclose(centres[:, 2], 0.2) and np.allclose(radii, 0.0095 * 1.2), "sphere centres of a turned clump")

# The envelope of one sphere (r, centre height zc) over a square of area A: pi r^2 zc + (2/3) pi r^3 of
# volume under it, 0 elsewhere. On a fine grid the mean comes within 0.5 % of that over A.
ts.GRID = 0.0004
r, zc = 0.0095, 0.1
mean = ts.mean_surface(np.array([[0.0, 0.0, zc]]), np.array([r]), (-0.03, -0.03), (0.03, 0.03))
exact = (math.pi * r * r * zc + 2.0 / 3.0 * math.pi * r ** 3) / 0.06 ** 2
check(abs(mean - exact) < 0.005 * exact, "one sphere's envelope: %.6g against %.6g m" % (mean, exact))
ts.GRID = 0.005

# Each variant's bed, bin and window: the longer bin's own bed over the same window, 'window' on that
# bed over +-0.45 m, the deeper bin's bed of 8 layers, dt4 on the base bed of its seed.
conv = study_tools.tool_module("convergence")
geometry = {v: ts.variant_geometry(rig, conv, v, "1311", 2 if v == "dt4_s2" else 1)
            for v in ["base", "longer", "window", "deeper", "dt4_s2"]}
check(geometry["base"] == ("reduced_gemm1311_x0.6_l5_s1.h5", [-0.6, -0.24], [0.6, 0.24], (-0.25, 0.25)), "base geometry")
check(geometry["longer"] == ("reduced_gemm1311_x0.9_l5_s1.h5", [-0.9, -0.24], [0.9, 0.24], (-0.25, 0.25)), "longer")
check(geometry["window"] == ("reduced_gemm1311_x0.9_l5_s1.h5", [-0.9, -0.24], [0.9, 0.24], (-0.45, 0.45)), "window")
check(geometry["deeper"][0] == "reduced_gemm1311_x0.6_l8_s1.h5", "deeper's own bed")
check(geometry["dt4_s2"][0] == "reduced_gemm1311_x0.6_l5_s2.h5", "dt4 on seed 2's base bed")

# A bed of flat clumps 2 cm apart at 0.2 m, those over the wheel's strip (|y| < 0.085 m, x in the
# window -0.25 ... 0.25 m) 10 mm higher: the strip stands about 10 mm x (1 - its share of the bin,
# 0.17) above the bin's mean.
beds = os.path.join(d, "beds")
os.makedirs(beds)
pos = []
for x in np.arange(-0.59, 0.59, 0.02):
    for y in np.arange(-0.23, 0.23, 0.02):
        raised = -0.25 <= x < 0.25 and abs(y) < 0.085
        pos.append([x, y, 0.21 if raised else 0.2])
write_bed(os.path.join(beds, "reduced_gemm1311_x0.6_l5_s1.h5"), pos, [[1, 0, 0, 0]] * len(pos), [1.0] * len(pos))
ledger = os.path.join(d, "cases.csv")
with open(ledger, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["variant", "material", "slip", "sinkage_m", "bed_seed"])
    w.writerow(["base", "1311", "0.2", "0.015", ""])
    w.writerow(["dt4", "1311", "0.2", "0.016", ""])      # the base bed of seed 1
    w.writerow(["longer", "1311", "0.2", "0.017", ""])   # a bed of its own, not here
    w.writerow(["base", "1311", "0.2", "0.014", "2"])    # seed 2's bed is not here
table = os.path.join(d, "track.csv")
with open(table, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(ts.HEADER)
    w.writerow(["base", "1311", "2", "0.2", "reduced_gemm1311_x0.6_l5_s2.h5", "0.26", "0.261", "0.001", "0.014", "0.015"])
    w.writerow(["base", "1311", "", "0.2", "stale", "0", "0", "0", "0", "0"])  # recomputed, not kept
subprocess.check_call([sys.executable, os.path.join(fake_result.TOOLS, "track_sinkage"), "--ledger", ledger,
                       "--beds", beds, "-o", table], stdout=subprocess.DEVNULL)
rows = {(r["variant"], r["bed_seed"]): r for r in csv.DictReader(open(table))}
check(set(rows) == {("base", ""), ("dt4", ""), ("base", "2")}, "cases read: %s" % sorted(rows))
b = rows[("base", "")]
offset = float(b["track_offset_m"])
check(0.0075 < offset < 0.0090, "the raised strip's offset: %.5f m" % offset)
check(abs(float(b["track_height_m"]) - float(b["surface_height_m"]) - offset) < 2e-6, "offset = track - bin")
check(abs(float(b["track_sinkage_m"]) - (0.015 + offset)) < 1e-6 and b["bed_file"] == "reduced_gemm1311_x0.6_l5_s1.h5",
      "track sinkage = sinkage + offset")
check(abs(float(rows[("dt4", "")]["track_sinkage_m"]) - (0.016 + offset)) < 1e-6, "dt4 on the base bed")
check(rows[("base", "2")]["track_sinkage_m"] == "0.015", "a case whose bed is gone keeps its row")
print("track sinkage: OK")
