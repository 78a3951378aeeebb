#!/usr/bin/python3
"""Reads a grit result with h5py and checks the documented layout (docs/scenes.md, "Results").

usage: check_layout.py RESULT.h5 [--wheel]
Exits non-zero naming the first thing that is missing or inconsistent.
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
str_attr = lambda v: v.decode() if isinstance(v, bytes) else v  # VL str, or bytes from older files


def fail(msg):
    print("layout check FAILED: " + msg)
    sys.exit(1)


def main():
    path = sys.argv[1]
    wheel = "--wheel" in sys.argv
    with h5py.File(path, "r") as f:
        for a in ["scene", "scene_file", "grit_version", "git_commit", "threads", "time_step_s",
                  "rayleigh_fraction", "status"]:
            if a not in f.attrs:
                fail("root attribute '%s' missing" % a)
        if not isinstance(f.attrs["status"], str):
            fail("status is %r, not a variable-length UTF-8 string" % type(f.attrs["status"]))
        if str_attr(f.attrs["status"]) != "finished":
            fail("status is %r" % f.attrs["status"])
        # A finished run says where the soil's time went and how often its lists were rebuilt.
        phases = ["phase_integrate_s", "phase_rebuild_s", "phase_pairs_s", "phase_walls_s", "phase_reduce_s"]
        for a in ["wall_time_s", "neighbour_rebuilds"] + phases:
            if a not in f.attrs:
                fail("root attribute '%s' missing" % a)
        if not (f.attrs["neighbour_rebuilds"] >= 1 and all(f.attrs[a] >= 0 for a in phases)
                and sum(f.attrs[a] for a in phases) <= f.attrs["wall_time_s"]):
            fail("phase times or rebuild count out of range")
        if not str_attr(f.attrs["scene"]).startswith("grit: 1"):
            fail("the scene attribute does not hold the resolved scene")
        ts = f["timeseries"]
        columns = str_attr(ts.attrs["columns"]).split(",")
        need = ["time", "kinetic_energy", "contacts"]
        if wheel:
            need += ["wheel_x", "wheel_z", "wheel_qw", "wheel_vx", "wheel_wy", "net_traction", "gross_traction",
                     "vertical_force", "sinkage", "slip", "motor_torque"]
        for c in need:
            if c not in columns or c not in ts:
                fail("timeseries column '%s' missing" % c)
        n = len(ts["time"])
        if n < 2:
            fail("only %d timeseries records" % n)
        for c in columns:
            if len(ts[c]) != n:
                fail("column %s has %d records, time has %d" % (c, len(ts[c]), n))
        # Every column says its SI unit; the traction columns say their sign rules (Eqs. 15, 16).
        units = {"time": "s", "kinetic_energy": "J", "contacts": "1", "wheel_x": "m", "wheel_qw": "1",
                 "wheel_vx": "m/s", "wheel_wy": "rad/s", "net_traction": "N", "gross_traction": "N",
                 "sinkage": "m", "slip": "1", "motor_torque": "N m"}
        for c in columns:
            u = ts[c].attrs.get("units")
            u = u.decode() if isinstance(u, bytes) else u
            if not u or (c in units and u != units[c]):
                fail("column %s has units %r, expected %r" % (c, u, units.get(c, "an SI unit")))
        if wheel and "Eq. 15" not in str(ts["net_traction"].attrs.get("description", "")):
            fail("net_traction has no description naming its sign rule (Eq. 15)")
        t = ts["time"][:]
        if not all(t[k] < t[k + 1] for k in range(n - 1)):
            fail("time is not increasing")
        snaps = sorted(f["snapshots"].keys())
        if len(snaps) < 2:
            fail("fewer than two snapshots")
        for s in snaps:
            g = f["snapshots"][s]
            nc, ns = int(g.attrs["clumps"]), int(g.attrs["spheres"])
            shapes = {"position": (nc, 3), "orientation": (nc, 4), "velocity": (nc, 3), "angular_velocity": (nc, 3),
                      "template": (nc,), "id": (nc,), "sphere_position": (ns, 3), "sphere_radius": (ns,),
                      "sphere_owner": (ns,)}
            for name, shape in shapes.items():
                if g[name].shape != shape:
                    fail("%s/%s has shape %s, expected %s" % (s, name, g[name].shape, shape))
                if "units" not in g[name].attrs:
                    fail("%s/%s has no units" % (s, name))
            if wheel:
                v = g["meshes/wheel/vertices"]
                if v.shape[1] != 3 or f["meshes/wheel/triangles"].shape[1] != 3:
                    fail("wheel mesh datasets malformed in " + s)
        summary = f["summary"]
        for q in (["net_traction", "gross_traction", "sinkage", "slip"] if wheel else ["kinetic_energy"]):
            if q not in summary or "mean" not in summary[q].attrs or "std" not in summary[q].attrs:
                fail("summary/%s with mean and std missing" % q)
        if wheel:
            # The sinkage against the wheel's track: the sinkage's mean shifted by the track's offset,
            # strip minus bin, measured once on the bed (docs/scenes.md).
            a = summary.attrs
            for k in ["track_offset_m", "track_strip_height_m", "track_bin_height_m", "track_strip_x_lo_m",
                      "track_strip_x_hi_m", "track_strip_y_lo_m", "track_strip_y_hi_m"]:
                if k not in a:
                    fail("summary attribute %s missing" % k)
            if "track_sinkage" not in summary:
                fail("summary/track_sinkage missing")
            t, sk = summary["track_sinkage"].attrs, summary["sinkage"].attrs
            if abs(a["track_offset_m"] - (a["track_strip_height_m"] - a["track_bin_height_m"])) > 1e-12:
                fail("track_offset_m is not strip minus bin")
            if abs(t["mean"] - (sk["mean"] + a["track_offset_m"])) > 1e-12 or t["std"] != sk["std"]:
                fail("summary/track_sinkage is not the sinkage shifted by the track's offset")
            if not (a["track_strip_x_hi_m"] > a["track_strip_x_lo_m"] and a["track_strip_y_hi_m"] > a["track_strip_y_lo_m"]
                    and abs(a["track_offset_m"]) < 0.01):
                fail("the track's strip or offset is implausible")
    xmf = os.path.splitext(path)[0] + ".xmf"
    root = ET.parse(xmf).getroot()
    items = [d.text for d in root.iter("DataItem")]
    if not items:
        fail("the XDMF file references no data")
    with h5py.File(path, "r") as f:
        for text in items:
            name, dset = text.split(":")
            if name != os.path.basename(path) or dset not in f:
                fail("XDMF references %s, which the result does not hold" % text)
    print("layout check passed: %d records, %d snapshots, %d XDMF data items" % (n, len(snaps), len(items)))


if __name__ == "__main__":
    main()
