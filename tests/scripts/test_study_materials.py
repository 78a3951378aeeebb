#!/usr/bin/python3
"""tools/study_materials.py and tools/sweep's bed steps: restitution read from scenes/materials/gemm.yaml,
the strongly damped materials' beds at half the step, and the command line's own bed_step kept."""
import os
import sys

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, tools)
import study_tools  # noqa: E402
import study_materials  # noqa: E402

sweep = study_tools.tool_module("sweep")


def check(ok, what):
    if not ok:
        sys.exit("FAILED: " + what)


check(study_materials.restitution("1301") == 0.15 and study_materials.restitution("1636") == 0.75, "restitution")
check(study_materials.bed_step("1301") == 0.1 and study_materials.bed_step("1105") == 0.1, "damped beds at 0.1")
check(all(study_materials.bed_step(m) == 0.2 for m in ["1507", "1311", "1615", "1706", "1111", "1501", "1308",
                                                         "1636"]), "the others at the default")
try:
    study_materials.restitution("9999")
    check(False, "an unknown material raises")
except KeyError as e:
    check("gemm.yaml" in str(e) and "9999" in str(e), "the error names the file and the material")
rig = open(os.path.join(tools, "..", "scenes", "reduced", "rig.yaml")).read()
check(sweep.bed_step_sets(rig, [], "1301") == ["--set", "variables.bed_step=0.1"], "sweep sets 1301's step")
check(sweep.bed_step_sets(rig, [], "1311") == [], "sweep leaves the default alone")
check(sweep.bed_step_sets(rig, ["variables.bed_step=0.05"], "1301") == [], "the command line's step wins")
check(sweep.bed_step_sets("bed:\n  file: x.h5\n", [], "1301") == [], "a scene without bed_step")
print("study materials and bed steps: OK")
