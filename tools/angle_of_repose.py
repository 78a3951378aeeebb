#!/usr/bin/python3
"""Angle of repose of a slumped heap (scenes/checks/repose.yaml) from a result's last snapshot.

usage: tools/angle_of_repose.py RESULT.h5 [--column 0.01]
Column tops along x (the highest sphere top in each column of width --column m, over the whole
width) give the heap's profile; a least-squares line through the columns whose top lies between 20 %
and 80 % of the highest gives the slope, and the angle is atan(-slope), in degrees. Prints the angle,
the heap height and the number of columns fitted.
"""
import argparse
import math

import h5py


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("--column", type=float, default=0.01)
    a = ap.parse_args()
    with h5py.File(a.result, "r") as f:
        last = sorted(f["snapshots"].keys())[-1]
        x = f["snapshots"][last]["sphere_position"][:]
        r = f["snapshots"][last]["sphere_radius"][:]
    tops = {}
    for (px, _, pz), pr in zip(x, r):
        k = int(math.floor(px / a.column))
        tops[k] = max(tops.get(k, 0.0), pz + pr)
    hmax = max(tops.values())
    pts = [((k + 0.5) * a.column, h) for k, h in sorted(tops.items()) if 0.2 * hmax < h < 0.8 * hmax]
    if len(pts) < 3:
        raise SystemExit("too few columns on the slope (%d) to fit" % len(pts))
    n = len(pts)
    mx = sum(p[0] for p in pts) / n
    mz = sum(p[1] for p in pts) / n
    slope = sum((p[0] - mx) * (p[1] - mz) for p in pts) / sum((p[0] - mx) ** 2 for p in pts)
    angle = math.degrees(math.atan(-slope))
    print("angle_of_repose_deg %.2f heap_height_m %.4f columns %d snapshot %s" % (angle, hmax, n, last))


if __name__ == "__main__":
    main()
