#!/usr/bin/python3
"""Plots net traction, gross traction and sinkage against slip, one line per material, like the
paper's Figs. 6-8 (and, with --materials, a chosen subset like Fig. 9), from a sweep table or from
the summaries of finished runs.

usage: tools/plot_traction.py SUMMARY.csv | RESULT.h5... [-o OUT.png] [--prescribed]
                              [--materials 1301,1311] [--reference REF.csv]
A SUMMARY.csv is what tools/sweep writes. For result files, each one's material comes from its
scene (bed.material). Points sit at the measured mean slip over the summary window (or, with
--prescribed, at the driver's slip). --reference adds a user-supplied curve (the CSV of tools/r2.py).
Error bars, where a sweep table has them, are twice the standard error of each window mean (batch
means; across seeds for rows averaged over bed seeds). SI units.
"""
import argparse
import collections
import csv
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


NAN = float("nan")
QUANTITY_KEYS = ["net_traction_N", "gross_traction_N", "sinkage_m"]


def number(text):
    """A table cell as a number; NaN where it is empty or missing (tables from before a column)."""
    try:
        return float(text)
    except (TypeError, ValueError):
        return NAN


def scene_value(scene, section, key):
    """A value from the resolved scene text (YAML written by grit: block style, two-space indents)."""
    inside = False
    for line in scene.splitlines():
        if not line.startswith(" "):
            inside = line.rstrip(":") == section
            continue
        if inside and line.strip().startswith(key + ":"):
            return line.split(":", 1)[1].strip()
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", nargs="+")
    ap.add_argument("-o", "--output", default="traction.png")
    ap.add_argument("--prescribed", action="store_true", help="use the prescribed slip, not the measured one")
    ap.add_argument("--materials", help="comma-separated subset to plot")
    ap.add_argument("--reference", help="reference curve CSV: slip,net_traction_N,gross_traction_N,sinkage_m")
    a = ap.parse_args()
    rows = collections.defaultdict(list)
    if a.results[0].endswith(".csv"):
        with open(a.results[0]) as f:
            for r in csv.DictReader(f):
                slip = float(r["slip" if a.prescribed else "actual_slip"])
                err = [2 * number(r.get(q)) for q in ("net_traction_sem_N", "gross_traction_sem_N", "sinkage_sem_m")]
                rows[r["material"]].append((slip, float(r["net_traction_N"]), float(r["gross_traction_N"]),
                                            float(r["sinkage_m"])) + tuple(err))
    for path in [p for p in a.results if not p.endswith(".csv")]:
        with h5py.File(path, "r") as f:
            if "summary" not in f:
                print("skipping %s: no summary (unfinished run)" % path)
                continue
            s = f["summary"]
            scene = f.attrs["scene"].decode()
            material = scene_value(scene, "bed", "material") or "?"
            slip = s["slip"].attrs["mean"]
            if a.prescribed:
                for line in scene.splitlines():
                    if line.strip().startswith("slip:"):
                        slip = float(line.split(":", 1)[1])
            rows[material].append((slip, s["net_traction"].attrs["mean"], s["gross_traction"].attrs["mean"],
                                   s["sinkage"].attrs["mean"], NAN, NAN, NAN))
    if a.materials:
        keep = set(a.materials.split(","))
        rows = {m: v for m, v in rows.items() if m in keep}
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    if a.reference:
        # The reference CSV is tools/r2.py's, read (and checked) the same way; empty cells are left out.
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import r2
        ref = sorted(r2.read_table(a.reference, ["slip"] + QUANTITY_KEYS, optional=QUANTITY_KEYS),
                     key=lambda r: r["slip"])
        for key, ax in zip(QUANTITY_KEYS, axes):
            pts = [(100 * r["slip"], r[key]) for r in ref if r[key] is not None]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "ks--", label="reference")
    labels = ["net traction (N)", "gross traction (N)", "sinkage (m)"]
    for material, pts in sorted(rows.items()):
        pts.sort()
        for k, ax in enumerate(axes):
            # No bar for a NaN error (a run without a standard error); matplotlib refuses all-NaN errors.
            err = [p[k + 4] for p in pts]
            ax.errorbar([100 * p[0] for p in pts], [p[k + 1] for p in pts],
                        yerr=err if any(e == e for e in err) else None, fmt="o-", capsize=3, label=material)
    # Every figure spans at least the paper's slips (-5.9 ... 54.8 %), so figures of partial sweeps
    # compare with each other and with Figs. 6-8, and a sweep of one slip is not zoomed to round-off.
    xs = [100 * p[0] for pts in rows.values() for p in pts]
    lo, hi = min(xs + [-5.9]), max(xs + [54.8])
    for ax, label in zip(axes, labels):
        ax.set_xlim(lo - 3, hi + 3)
        ax.set_xlabel("slip (%)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print("wrote %s (%d materials, %d runs)" % (a.output, len(rows), sum(len(v) for v in rows.values())))


if __name__ == "__main__":
    main()
