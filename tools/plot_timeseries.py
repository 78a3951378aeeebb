#!/usr/bin/python3
"""Plots a wheel run's timeseries like the paper's Fig. 5: net traction, gross traction, vertical
force and sinkage against the wheel's forward position (or time), with the summary window shaded.

usage: tools/plot_timeseries.py RESULT.h5 [-o OUT.png] [--time]
Reads the HDF5 written by `grit run` (h5py, matplotlib). SI units on every axis.
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output", help="PNG to write (default: beside the result)")
    ap.add_argument("--time", action="store_true", help="plot against time instead of wheel x")
    a = ap.parse_args()
    with h5py.File(a.result, "r") as f:
        ts = f["timeseries"]
        if "net_traction" not in ts:
            raise SystemExit("%s has no wheel columns (a scene without a wheel?)" % a.result)
        x = ts["time"][:] if a.time else ts["wheel_x"][:]
        data = {k: ts[k][:] for k in ["net_traction", "gross_traction", "vertical_force", "sinkage", "slip"]}
        window = f["summary"].attrs["window"].decode() if "summary" in f else ""
        summary = {k: f["summary"][k].attrs["mean"] for k in f["summary"]} if "summary" in f else {}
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
    fig.suptitle(a.result)
    fig.tight_layout()
    out = a.output or a.result.rsplit(".", 1)[0] + "_timeseries.png"
    fig.savefig(out, dpi=120)
    print("wrote " + out)


if __name__ == "__main__":
    main()
