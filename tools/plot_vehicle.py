#!/usr/bin/python3
"""Plots a vehicle run: each soil-coupled wheel's vertical soil force, sinkage and slip, and the
chassis' forward position, against time. Sinkage is drawn against the bed's own surface under the
wheel (body_<name>_local_sinkage, solid; none off the bed) where the result has it, and against
the bed's mean surface (body_<name>_sinkage, dotted).

usage: tools/plot_vehicle.py RESULT.h5 [-o OUT.png] [--chassis NAME]
Wheels are the bodies with body_<name>_slip columns (wheel_radius set in the scene). SI units.
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output")
    ap.add_argument("--chassis", default="chassis")
    a = ap.parse_args()
    with h5py.File(a.result, "r") as f:
        ts = f["timeseries"]
        t = ts["time"][:]
        wheels = sorted(c[len("body_"):-len("_slip")] for c in ts if c.startswith("body_") and c.endswith("_slip"))
        if not wheels:
            raise SystemExit("%s has no wheel slip columns (set wheel_radius on the wheel bodies)" % a.result)
        data = {w: {q: ts["body_%s_%s" % (w, q)][:] for q in ["soil_fz", "sinkage", "slip"]} for w in wheels}
        for w in wheels:
            if "body_%s_local_sinkage" % w in ts:
                data[w]["local_sinkage"] = ts["body_%s_local_sinkage" % w][:]
        x = ts["body_%s_x" % a.chassis][:] if "body_%s_x" % a.chassis in ts else None
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for w in wheels:
        axes[0].plot(t, data[w]["soil_fz"], lw=0.7, label=w)
        if "local_sinkage" in data[w]:
            line = axes[1].plot(t, data[w]["local_sinkage"], lw=0.7, label=w)[0]
            axes[1].plot(t, data[w]["sinkage"], ":", lw=0.7, color=line.get_color())
        else:
            axes[1].plot(t, data[w]["sinkage"], lw=0.7, label=w)
        axes[2].plot(t, data[w]["slip"], lw=0.7, label=w)
    axes[0].set_ylabel("vertical soil force (N)")
    local = any("local_sinkage" in data[w] for w in wheels)
    axes[1].set_ylabel("sinkage (m)\nlocal; mean surface dotted" if local else "sinkage (m)")
    axes[2].set_ylabel("slip")
    axes[2].set_ylim(-0.5, 1.0)
    if x is not None:
        axes[3].plot(t, x, "k", lw=0.8)
    axes[3].set_ylabel("%s x (m)" % a.chassis)
    axes[3].set_xlabel("time (s)")
    axes[0].legend(fontsize=7, ncol=4)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(a.result)
    fig.tight_layout()
    out = a.output or a.result.rsplit(".", 1)[0] + "_vehicle.png"
    fig.savefig(out, dpi=120)
    print("wrote " + out)


if __name__ == "__main__":
    main()
