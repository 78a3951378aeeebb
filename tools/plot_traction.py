#!/usr/bin/python3
"""Plots net traction, gross traction and sinkage against slip, one line per material, like the
paper's Figs. 6-8 (and, with --materials, a chosen subset like Fig. 9), from a sweep table or from
the summaries of finished runs.

usage: tools/plot_traction.py SUMMARY.csv | RESULT.h5... [-o OUT.png] [--prescribed]
                              [--materials 1301,1311] [--reference REF.csv [--best N]]
A SUMMARY.csv is what tools/sweep writes. For result files, each one's material comes from its
scene (bed.material). Points sit at the measured mean slip over the summary window (or, with
--prescribed, at the driver's slip). --reference adds a user-supplied curve (the CSV of tools/r2.py).
--best N (with --reference) draws in each panel only the N materials (of those --materials leaves)
whose curve matches the reference best there, by tools/r2.py's R^2 (paper Eq. 17) at the points'
slips, listed best first with their R^2, as the paper's Fig. 9 does; a material with no R^2 (fewer
than two reference points inside its slips) is not drawn.
Error bars, where a sweep table has them, are twice the standard error of each window mean (batch
means; across seeds for rows averaged over bed seeds). SI units.
"""
import argparse
import collections
import csv
import os
import sys

import h5py


def str_attr(v):
    """A string attribute: grit writes variable-length UTF-8 (str); older files hold bytes."""
    return v.decode() if isinstance(v, bytes) else v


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
    ap.add_argument("--best", type=int, metavar="N",
                    help="with --reference: per panel, the N best-matching materials by R^2, best first")
    a = ap.parse_args()
    if a.best is not None and (not a.reference or a.best < 1):
        ap.error("--best N needs --reference and N >= 1")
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
            scene = str_attr(f.attrs["scene"])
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
    # Each panel's materials in drawing order, with their legend labels: all of them by name, or
    # with --best the best-matching ones, best first.
    panels = [[(m, m) for m in sorted(rows)] for _ in QUANTITY_KEYS]
    if a.reference:
        # The reference CSV is tools/r2.py's, read (and checked) the same way; empty cells are left out.
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import r2
        ref = r2.read_reference(a.reference)
        for key, ax in zip(QUANTITY_KEYS, axes):
            pts = [(100 * r["slip"], r[key]) for r in ref if r[key] is not None]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "ks--", label="reference")
        if a.best:
            # R^2 of the curves as drawn: each point at the slip it is plotted at.
            ours = [{"material": m, "actual_slip": p[0], "net_traction_N": p[1], "gross_traction_N": p[2],
                     "sinkage_m": p[3]} for m, pts in rows.items() for p in pts]
            table = r2.r2_rows(ours, ref)
            n = len(QUANTITY_KEYS)
            for k, key in enumerate(QUANTITY_KEYS):
                given = sum(1 for r in ref if r[key] is not None)
                ranked = sorted((r for r in table if r[1 + k] == r[1 + k]), key=lambda r: (-r[1 + k], r[0]))
                # A curve that covers fewer of the reference's slips is judged on fewer points: say so.
                panels[k] = [(r[0], "%s (R$^2$ %.3f%s)" % (r[0], r[1 + k], "" if r[1 + n + k] == given else
                                                             " on %d of %d points" % (r[1 + n + k], given)))
                             for r in ranked[:a.best]]
    labels = ["net traction (N)", "gross traction (N)", "sinkage (m)"]
    # One colour per material in every panel, as the default cycle gives them in name order.
    colour = {m: "C%d" % (i % 10) for i, m in enumerate(sorted(rows))}
    for k, ax in enumerate(axes):
        for material, label in panels[k]:
            pts = sorted(rows[material])
            # No bar for a NaN error (a run without a standard error); matplotlib refuses all-NaN errors.
            err = [p[k + 4] for p in pts]
            ax.errorbar([100 * p[0] for p in pts], [p[k + 1] for p in pts], yerr=err if any(e == e for e in err)
                        else None, fmt="o-", capsize=3, color=colour[material], label=label)
    # Every figure spans at least the paper's slips (-5.9 ... 54.8 %), so figures of partial sweeps
    # compare with each other and with Figs. 6-8, and a sweep of one slip is not zoomed to round-off.
    xs = [100 * p[0] for pts in rows.values() for p in pts]
    lo, hi = min(xs + [-5.9]), max(xs + [54.8])
    for ax, label in zip(axes, labels):
        ax.set_xlim(lo - 3, hi + 3)
        ax.set_xlabel("slip (%)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes if a.best else axes[:1]:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print("wrote %s (%d materials, %d runs)" % (a.output, len(rows), sum(len(v) for v in rows.values())))
    if a.best:
        for key, panel in zip(QUANTITY_KEYS, panels):
            print("best %s: %s" % (key, ", ".join(label.replace("R$^2$", "R^2") for _, label in panel) or "none"))


if __name__ == "__main__":
    main()
