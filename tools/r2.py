#!/usr/bin/python3
"""R^2 of simulated tractive performance against a reference curve, as the paper's Eq. 17:

    R^2 = 1 - sum_i (y_i - yhat_i)^2 / sum_i (y_i - ybar)^2

with y_i the reference values at the reference slips, ybar their mean, and yhat_i our curve
(linear interpolation of a material's sweep points in slip) at those slips. Reference points outside
a material's simulated slip range are left out (and reported).

usage: tools/r2.py SUMMARY.csv REFERENCE.csv [--slip actual|prescribed] [-o PREFIX]

SUMMARY.csv is the table tools/sweep writes. REFERENCE.csv is any curve the user supplies, with a
header row and columns (SI units, slip as a fraction; docs/comparison.md):
    slip,net_traction_N,gross_traction_N,sinkage_m
An empty cell means "not measured at this slip": that point is left out of that quantity only.
The paper's lab points (Shinone et al., 2010) are not published as numbers, so grit ships none: use
your own measurements or digitised values. Writes PREFIX.md (a Table-3-like Markdown table) and
PREFIX.csv (default PREFIX: r2 beside SUMMARY.csv), and prints the table.
"""
import argparse
import collections
import csv
import math
import os

QUANTITIES = [("net_traction_N", "Net traction"), ("gross_traction_N", "Gross traction"), ("sinkage_m", "Sinkage")]
SUMMARY_COLUMNS = ["material", "slip", "actual_slip"] + [q for q, _ in QUANTITIES]


def read_table(path, need, optional=()):
    """Rows of a CSV file as dicts of floats (None for an empty optional cell); a clear error naming
    the file, line and column for anything else."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise SystemExit("%s: cannot read (%s)" % (path, e.strerror))
    with f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        missing = [c for c in need if c not in header]
        if missing:
            raise SystemExit("%s: missing column(s) %s; expected a header row with %s" %
                             (path, ",".join(missing), ",".join(need)))
        rows = []
        for r in reader:
            row = {}
            for col in need:
                text = (r[col] or "").strip()
                if col == "material":
                    if not text:
                        raise SystemExit("%s, line %d, column material: empty; expected a material name" %
                                         (path, reader.line_num))
                    row[col] = text
                    continue
                if not text and col in optional:
                    row[col] = None
                    continue
                try:
                    v = float(text)
                except ValueError:
                    v = float("nan")
                if not math.isfinite(v):
                    raise SystemExit("%s, line %d, column %s: '%s'; expected a finite number in SI units%s" %
                                     (path, reader.line_num, col, text,
                                      " (or an empty cell for not measured)" if col in optional else ""))
                row[col] = v
            rows.append(row)
    if not rows:
        raise SystemExit("%s: no data rows below the header" % path)
    return rows


def interp(xs, ys, x):
    for k in range(len(xs) - 1):
        if xs[k] <= x <= xs[k + 1]:
            t = 0.0 if xs[k + 1] == xs[k] else (x - xs[k]) / (xs[k + 1] - xs[k])
            return ys[k] + t * (ys[k + 1] - ys[k])
    if len(xs) == 1 and x == xs[0]:
        return ys[0]
    return None


def r_squared(ref, ours):
    mean = sum(ref) / len(ref)
    total = sum((y - mean) ** 2 for y in ref)
    resid = sum((y - h) ** 2 for y, h in zip(ref, ours))
    return float("nan") if total == 0 else 1.0 - resid / total


def read_reference(path):
    """A reference CSV's rows (read_table), sorted by slip."""
    quantities = [q for q, _ in QUANTITIES]
    return sorted(read_table(path, ["slip"] + quantities, optional=quantities), key=lambda r: r["slip"])


def r2_rows(summary_rows, ref, slip_key="actual_slip"):
    """Per material (sorted by name): [material, R^2 of each of QUANTITIES, points used of each], of a
    sweep table's rows (read_table with SUMMARY_COLUMNS) against reference rows (read_reference);
    our points sit at `slip_key` ('actual_slip' or 'slip')."""
    quantities = [q for q, _ in QUANTITIES]
    curves = collections.defaultdict(list)
    for r in summary_rows:
        curves[r["material"]].append(r)
    rows = []
    for material in sorted(curves):
        pts = sorted(curves[material], key=lambda r: r[slip_key])
        xs = [r[slip_key] for r in pts]
        values, used_counts = [], []
        for q in quantities:
            ys = [r[q] for r in pts]
            used = [(r[q], interp(xs, ys, r["slip"])) for r in ref if r[q] is not None]
            used = [(y, h) for y, h in used if h is not None]
            values.append(r_squared([y for y, _ in used], [h for _, h in used]) if len(used) >= 2 else float("nan"))
            used_counts.append(len(used))
        rows.append([material] + values + used_counts)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary")
    ap.add_argument("reference")
    ap.add_argument("--slip", choices=["actual", "prescribed"], default="actual",
                    help="which slip our points sit at (default: the measured mean slip)")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    quantities = [q for q, _ in QUANTITIES]
    ref = read_reference(a.reference)
    rows = r2_rows(read_table(a.summary, SUMMARY_COLUMNS), ref, "actual_slip" if a.slip == "actual" else "slip")
    given = [len([r for r in ref if r[q] is not None]) for q in quantities]
    prefix = a.output or os.path.join(os.path.dirname(os.path.abspath(a.summary)), "r2")
    with open(prefix + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["material"] + quantities + [q + "_points_used" for q in quantities])
        w.writerows(rows)
    n = len(quantities)
    lines = ["| Material | " + " | ".join(t for _, t in QUANTITIES) + " | reference points used (%s) |" %
             " / ".join(t.lower() for _, t in QUANTITIES),
             "|---|" + "---|" * (n + 1)]
    for r in rows:
        lines.append("| %s | %s | %s |" % (r[0], " | ".join("%.4f" % v for v in r[1:1 + n]),
                                           " / ".join("%d of %d" % (u, g) for u, g in zip(r[1 + n:], given))))
    text = "\n".join(lines) + "\n"
    with open(prefix + ".md", "w") as f:
        f.write("R^2 (paper Eq. 17) against %s; nan where fewer than two reference points fall within a "
                "material's simulated slips, or the reference values do not vary.\n\n" % os.path.basename(a.reference)
                + text)
    print(text, end="")


if __name__ == "__main__":
    main()
