#!/usr/bin/python3
"""Plots how net traction, gross traction and sinkage develop along the wheel's travel, from the
table of tools/run_in: one column of panels per material, one line per slip (darker for larger
slip), the averaging window shaded. A trend that runs on into the window says the run-in before it
is too short; a bump at the same x for every slip of a material says its bed has a feature there.

usage: tools/plot_run_in.py RUN_IN.csv [-o OUT.png] [--variant base] [--seed ''] [--materials 1311,1706]
--variant and --seed pick the cases (default: the base rig on seed 1's bed, whose seed column is
empty). The shaded window is each material's first case's (the table's window columns). SI units,
sinkage in mm.
"""
import argparse
import collections
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [("net_traction_N", "net traction (N)", 1.0), ("gross_traction_N", "gross traction (N)", 1.0),
          ("sinkage_m", "sinkage (mm)", 1000.0)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table")
    ap.add_argument("-o", "--output", default="run_in.png")
    ap.add_argument("--variant", default="base")
    ap.add_argument("--seed", default="", help="bed seed ('' for seed 1's folder)")
    ap.add_argument("--materials", default="", help="comma-separated subset (default: all in the table)")
    a = ap.parse_args()
    keep = {m.strip() for m in a.materials.split(",") if m.strip()}
    cases = collections.defaultdict(lambda: collections.defaultdict(list))
    with open(a.table) as f:
        for r in csv.DictReader(f):
            if r["variant"] != a.variant or r["bed_seed"] != a.seed or (keep and r["material"] not in keep):
                continue
            cases[r["material"]][float(r["slip"])].append(r)
    if not cases:
        raise SystemExit("tools/plot_run_in.py: %s has no cases of variant '%s', seed '%s'" % (a.table, a.variant,
                                                                                          a.seed))
    materials = sorted(cases)
    fig, axes = plt.subplots(3, len(materials), figsize=(3.6 * len(materials) + 1, 8.5), squeeze=False,
                             sharex=True)
    cmap = plt.get_cmap("viridis")
    for col, m in enumerate(materials):
        slips = sorted(cases[m])
        first = cases[m][slips[0]][0]
        lo, hi = float(first["window_lo"]), float(first["window_hi"])
        for slip in slips:
            rows = sorted(cases[m][slip], key=lambda r: float(r["x_lo"]))
            x = [0.5 * (float(r["x_lo"]) + float(r["x_hi"])) for r in rows]
            # Colour by slip over the paper's range (-5.9 ... 54.8 %), the same in every panel.
            c = cmap(min(1.0, max(0.0, (slip + 0.059) / 0.607)) * 0.9)
            for row, (key, _, scale) in enumerate(PANELS):
                axes[row][col].plot(x, [scale * float(r[key]) for r in rows], "-", color=c, lw=1.2,
                                    label="%g %%" % (100 * slip))
        axes[0][col].set_title(m)
        for row, (_, label, _) in enumerate(PANELS):
            ax = axes[row][col]
            ax.axvspan(lo, hi, color="0.9", zorder=0)
            ax.grid(alpha=0.3)
            if col == 0:
                ax.set_ylabel(label)
        axes[-1][col].set_xlabel("wheel x (m)")
        axes[0][col].legend(fontsize=7, title="slip", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(a.output, dpi=80)
    print("wrote %s (%d materials, %d cases)" % (a.output, len(materials), sum(len(v) for v in cases.values())))


if __name__ == "__main__":
    main()
