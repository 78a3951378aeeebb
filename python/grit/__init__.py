"""grit: granular soil (DEM) that a Python program drives, SI units throughout.

    import grit
    soil = grit.Soil.from_scene("scene.yaml")          # or grit.Soil(); add_material(...), ...
    body = soil.add_body(vertices, triangles, soil.find_material("steel"))
    soil.set_body_state(body, position, velocity=(0.1, 0, 0))
    soil.advance(1e-3)
    force, torque = soil.body_wrench(body)

`read_result` reads a result file (result.h5 of `grit run` or `run_scene`) into numpy arrays.
"""
from ._grit import (Error, Soil, MaterialHandle, TemplateHandle, WallHandle, BodyHandle,  # noqa: F401
                    read_mesh, run_scene, __version__)


def read_result(path):
    """A result file as numpy arrays: {'timeseries': {column: array}, 'summary': {quantity:
    {'mean', 'std', 'samples'}}, 'snapshots': [{'time', 'step', 'position', ...}], 'attrs': {...}}.
    Units are SI (docs/scenes.md lists each column's)."""
    import h5py

    def text(v):
        return v.decode() if isinstance(v, bytes) else v

    out = {"timeseries": {}, "summary": {}, "snapshots": [], "attrs": {}}
    with h5py.File(path, "r") as f:
        out["attrs"] = {k: text(v) for k, v in f.attrs.items()}
        if "timeseries" in f:
            for k in text(f["timeseries"].attrs["columns"]).split(","):
                out["timeseries"][k] = f["timeseries"][k][()]
        if "summary" in f:
            for k, g in f["summary"].items():
                out["summary"][k] = {a: text(v) for a, v in g.attrs.items()}
        if "snapshots" in f:
            for name in sorted(f["snapshots"]):
                g = f["snapshots"][name]
                snap = {a: text(v) for a, v in g.attrs.items()}
                snap.update({k: d[()] for k, d in g.items()})
                out["snapshots"].append(snap)
    return out
