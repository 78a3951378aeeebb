#!/usr/bin/python3
"""R^2 of simulated tractive performance against a reference curve, as the paper's Eq. 17:

    R^2 = 1 - sum_i (y_i - yhat_i)^2 / sum_i (y_i - ybar)^2

with y_i the reference values at the reference slips, ybar their mean, and yhat_i our curve
(linear interpolation of a material's sweep points in slip) at those slips. Reference points outside
a material's simulated slip range are left out (and reported).

usage: tools/r2.py SUMMARY.csv REFERENCE.csv [--slip actual|prescribed] [-o PREFIX]

SUMMARY.csv is the table tools/sweep writes. REFERENCE.csv is any curve the user supplies, with a
header row and columns (SI units, slip as a fraction):
    slip,net_traction_N,gross_traction_N,sinkage_m
The paper's lab points (Shinone et al., 2010) are not published as numbers, so grit ships none: use
your own measurements or digitised values. Writes PREFIX.md (a Table-3-like Markdown table) and
PREFIX.csv (default PREFIX: r2 beside SUMMARY.csv), and prints the table.
"""
import argparse
import collections
import csv
import os

QUANTITIES = [("net_traction_N", "Net traction"), ("gross_traction_N", "Gross traction"), ("sinkage_m", "Sinkage")]


def interp(xs, ys, x):
    for k in range(len(xs) - 1):
        if xs[k] <= x <= xs[k + 1]:
            t = 0.0 if xs[k + 1] == xs[k] else (x - xs[k]) / (xs[k + 1] - xs[k])
            return ys[k] + t * (ys[k + 1] - ys[k])
    return None


def r_squared(ref, ours):
    mean = sum(ref) / len(ref)
    total = sum((y - mean) ** 2 for y in ref)
    resid = sum((y - h) ** 2 for y, h in zip(ref, ours))
    return float("nan") if total == 0 else 1.0 - resid / total


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary")
    ap.add_argument("reference")
    ap.add_argument("--slip", choices=["actual", "prescribed"], default="actual",
                    help="which slip our points sit at (default: the measured mean slip)")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    with open(a.reference) as f:
        ref = [r for r in csv.DictReader(f)]
    need = ["slip"] + [q for q, _ in QUANTITIES]
    for col in need:
        if not ref or col not in ref[0]:
            raise SystemExit("%s: expected a header with columns %s" % (a.reference, ",".join(need)))
    ref.sort(key=lambda r: float(r["slip"]))
    curves = collections.defaultdict(list)
    with open(a.summary) as f:
        for r in csv.DictReader(f):
            curves[r["material"]].append(r)
    rows = []
    for material in sorted(curves):
        pts = sorted(curves[material], key=lambda r: float(r["actual_slip" if a.slip == "actual" else "slip"]))
        xs = [float(r["actual_slip" if a.slip == "actual" else "slip"]) for r in pts]
        row = [material]
        for q, _ in QUANTITIES:
            ys = [float(r[q]) for r in pts]
            pairs = [(float(r[q]), interp(xs, ys, float(r["slip"]))) for r in ref]
            used = [(y, h) for y, h in pairs if h is not None]
            row.append(r_squared([y for y, _ in used], [h for _, h in used]) if len(used) >= 2 else float("nan"))
        row.append(len([1 for r in ref if interp(xs, xs, float(r["slip"])) is not None]))
        rows.append(row)
    prefix = a.output or os.path.join(os.path.dirname(os.path.abspath(a.summary)), "r2")
    with open(prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["material"] + [q for q, _ in QUANTITIES] + ["reference_points_used"])
        w.writerows(rows)
    lines = ["| Material | " + " | ".join(t for _, t in QUANTITIES) + " | reference points used |",
             "|---|" + "---|" * (len(QUANTITIES) + 1)]
    for r in rows:
        lines.append("| %s | %s | %d of %d |" % (r[0], " | ".join("%.4f" % v for v in r[1:-1]), r[-1], len(ref)))
    text = "\n".join(lines) + "\n"
    with open(prefix + ".md", "w") as f:
        f.write("R^2 (paper Eq. 17) against %s\n\n" % os.path.basename(a.reference) + text)
    print(text, end="")


if __name__ == "__main__":
    main()
