"""The GEMM materials as the study's tools need them, read from scenes/materials/gemm.yaml (the file
the scenes include), so the tools follow the scene files instead of keeping a copy.

bed_step(code): the bed factory's step, as a fraction of the Rayleigh step, for material `code`.
Damping on the predicted velocity lowers the stable w dt of a contact as restitution falls (1.14 at
e = 0.35, 0.87 at e = 0.15; docs/granular.md). Beds of e^p >= 0.35 build stably at the default 0.2
(1706, 1308, 1507, 1501 and every e = 0.55 material), beds of e^p = 0.15 blow up there (1301), so
below 0.35 they build at 0.1.
"""
import os

import yaml

GEMM = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes", "materials", "gemm.yaml")
DEFAULT_BED_STEP = 0.2  # the scenes' bed_step variable
STABLE_RESTITUTION = 0.35  # the smallest e^p whose beds were seen to build stably at DEFAULT_BED_STEP
DAMPED_BED_STEP = 0.1


def restitution(code):
    """Particle-particle coefficient of restitution of GEMM material `code` (e.g. "1301")."""
    with open(GEMM) as f:
        doc = yaml.safe_load(f)
    name = "gemm%s" % code
    for p in doc.get("pairs", []):
        if p.get("materials") == [name, name]:
            return float(p["restitution"])
    raise KeyError("%s: no particle-particle pair for material '%s' (expected materials: [%s, %s])"
                   % (GEMM, code, name, name))


def bed_step(code):
    """Fraction of the Rayleigh step the bed of material `code` builds at."""
    return DEFAULT_BED_STEP if restitution(code) >= STABLE_RESTITUTION else DAMPED_BED_STEP
