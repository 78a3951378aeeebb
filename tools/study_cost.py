"""What the study's unfinished cases would cost on this machine (one thread each), estimated from
its finished ones, for `tools/study --list`.

A case's wall time is taken as proportional to its clumps times its steps: clumps to the bin's
length times its soil layers, steps to the simulated time over the time step, and the simulated
time to travel / (omega r (1 - slip)) plus half the driver's ramp (the carriage reaches full speed
over the ramp). The constant is each material's median over its finished cases of the base rig
(JKR contacts cost more per contact), or the median over all materials for one not run yet. The
rig's sizes and motion come from its resolved scene (`grit check`), so the estimate follows the
scene file and the convergence variants' overrides. An estimate: the machine's load moves a case's
wall time by 10-20 %.

CostModel(grit, scene, base_folder).hours(material, slip, sets) -> estimated core-hours, or None.
"""
import math
import statistics
import subprocess

import yaml

from study_tools import tool_module


def rig(grit, scene, sets):
    """(size, travel m, time step s, ramp s, omega r m/s) of the rig with these --set values; size is
    the bin's length (m) times its soil layers, to which its clump count is proportional."""
    cmd = [grit, "check", scene]
    for kv in sets:
        cmd += ["--set", kv]
    sc = yaml.safe_load(subprocess.check_output(cmd, stderr=subprocess.DEVNULL).decode())
    bed, w, solver = sc["bed"], sc["wheel"], sc["solver"]
    d = w["driver"]["settings"]
    size = (float(bed["box"]["hi"][0]) - float(bed["box"]["lo"][0])) * float(bed["layers"])
    return (size, float(solver["end_wheel_x"]) - float(w["start_x"]), float(solver["time_step"]),
            float(d.get("ramp_time", 0)), float(d["omega"]) * float(w["radius"]))


def work(r, simulated):
    """Clump-steps, in units of the size: size x simulated time / time step."""
    return r[0] * simulated / r[2]


def simulated_time(r, slip):
    return r[1] / (r[4] * (1 - slip)) + 0.5 * r[3]


class CostModel:
    def __init__(self, grit, scene, base_folder):
        self.grit, self.scene, self.rigs = grit, scene, {}
        sweep = tool_module("sweep")
        cols = sweep.COLUMNS[2:-1]
        wall, sim = cols.index("wall_time_s"), cols.index("simulated_time_s")
        base = self.rig([])
        per = {}
        for (mat, seed, slip), (vals, _) in sweep.kept_cases(base_folder).items():
            if seed is None and math.isfinite(vals[wall]) and math.isfinite(vals[sim]) and vals[sim] > 0:
                per.setdefault(mat, []).append(vals[wall] / work(base, vals[sim]))
        self.rate = {m: statistics.median(v) for m, v in per.items()}
        self.any = statistics.median([x for v in per.values() for x in v]) if per else None

    def rig(self, sets):
        key = tuple(sets)
        if key not in self.rigs:
            self.rigs[key] = rig(self.grit, self.scene, sets)
        return self.rigs[key]

    def hours(self, material, slip, sets, reached=0.0):
        """Core-hours of a case, or of its rest where it has already simulated `reached` seconds (a
        started case resumes from its checkpoint); None where no case has calibrated a rate."""
        rate = self.rate.get(material, self.any)
        if rate is None:
            return None
        r = self.rig(list(sets))
        return rate * work(r, max(0.0, simulated_time(r, slip) - reached)) / 3600

    def simulated(self, slip, sets):
        """Simulated time of a whole case (s)."""
        return simulated_time(self.rig(list(sets)), slip)
