#!/usr/bin/python3
"""Plots a wheel run's timeseries like the paper's Fig. 5: net traction, gross traction, vertical
force and sinkage against the wheel's forward position (or time), with the summary window shaded.

usage: tools/plot_timeseries.py RESULT.h5|SERIES.csv [-o OUT.png] [--time] [--csv SERIES.csv]
Reads the HDF5 written by `grit run` (h5py, matplotlib). SI units on every axis. --csv also writes
the plotted columns (time s, wheel_x m, forces N, sinkage m, slip) and the summary's window and means
(as '# ' lines above the header) to a CSV, which this tool draws again in place of the result: the
validation report keeps such a table, so its Fig. 5-like figure is made again without the run.
"""
import argparse
import csv

import h5py


def str_attr(v):
    """A string attribute: grit writes variable-length UTF-8 (str); older files hold bytes."""
    return v.decode() if isinstance(v, bytes) else v


import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


COLUMNS = ["time", "wheel_x", "net_traction", "gross_traction", "vertical_force", "sinkage", "slip"]


def write_series(path, source, window, summary, data):
    """The series and the summary as a CSV: '# source:', '# window:' and '# mean NAME: VALUE' lines,
    then a header of COLUMNS and one row per record (17 significant digits, the run's numbers)."""
    with open(path, "w", newline="") as f:
        f.write("# source: %s\n# window: %s\n" % (source, window))
        for k in sorted(summary):
            f.write("# mean %s: %.17g\n" % (k, summary[k]))
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for row in zip(*(data[k] for k in COLUMNS)):
            w.writerow(["%.17g" % v for v in row])


def read_series(path):
    """(source, window, summary means, columns) of a CSV that write_series made."""
    source, window, summary, lines = path, "", {}, []
    with open(path) as f:
        for line in f:
            if line.startswith("# source: "):
                source = line[10:].strip()
            elif line.startswith("# window: "):
                window = line[10:].strip()
            elif line.startswith("# mean "):
                name, value = line[7:].split(":", 1)
                summary[name] = float(value)
            else:
                lines.append(line)
    rows = list(csv.DictReader(lines))
    missing = [k for k in COLUMNS if not rows or k not in rows[0]]
    if missing:
        raise SystemExit("%s: no rows, or missing column(s) %s; expected a CSV written by --csv" %
                         (path, ",".join(missing)))
    return source, window, summary, {k: [float(r[k]) for r in rows] for k in COLUMNS}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output", help="PNG to write (default: beside the result)")
    ap.add_argument("--time", action="store_true", help="plot against time instead of wheel x")
    ap.add_argument("--csv", help="also write the plotted series and the summary's means to this CSV")
    a = ap.parse_args()
    source = a.result
    if a.result.endswith(".csv"):
        source, window, summary, data = read_series(a.result)
    else:
        with h5py.File(a.result, "r") as f:
            ts = f["timeseries"]
            if "net_traction" not in ts:
                raise SystemExit("%s has no wheel columns (a scene without a wheel?)" % a.result)
            data = {k: ts[k][:] for k in COLUMNS}
            window = str_attr(f["summary"].attrs["window"]) if "summary" in f else ""
            summary = {k: float(f["summary"][k].attrs["mean"]) for k in f["summary"]} if "summary" in f else {}
    if a.csv:
        write_series(a.csv, source, window, summary, data)
    x = data["time"] if a.time else data["wheel_x"]
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    panels = [("net_traction", "net traction (N)"), ("gross_traction", "gross traction (N)"),
              ("vertical_force", "vertical force (N)"), ("sinkage", "sinkage (m)")]
    for ax, (key, label) in zip(axes, panels):
        ax.plot(x, data[key], lw=0.6)
        if key in summary:
            ax.axhline(summary[key], color="k", ls="--", lw=0.8, label="mean over %s: %.4g" % (window, summary[key]))
            if key == "sinkage" and "track_sinkage" in summary:
                # Against the surface of the strip the wheel runs over, not the bed's mean surface.
                ax.axhline(summary["track_sinkage"], color="C3", ls=":", lw=0.8,
                           label="against the wheel's track: %.4g" % summary["track_sinkage"])
            ax.legend(loc="best", fontsize=8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)" if a.time else "wheel x (m)")
    fig.suptitle(source)
    fig.tight_layout()
    out = a.output or a.result.rsplit(".", 1)[0] + "_timeseries.png"
    fig.savefig(out, dpi=120)
    print("wrote " + out)


if __name__ == "__main__":
    main()
