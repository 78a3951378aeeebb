#!/usr/bin/python3
"""tools/validation_report and tools/convergence --report-only on synthetic tables: every Section 5
finding is judged from the numbers (made to hold for some, fail for others), the convergence change
is computed against the base variant, figures are written, and missing inputs are reported."""
import csv
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
tools = os.path.join(here, "..", "..", "tools")
d = tempfile.mkdtemp(prefix="grit-report-")
cols = ["material", "slip", "net_traction_N", "net_traction_std_N", "gross_traction_N", "gross_traction_std_N",
        "sinkage_m", "sinkage_std_m", "actual_slip", "actual_slip_std", "vertical_force_N", "samples", "wall_time_s"]
# net, gross, sinkage per material (the same at both slips, scaled by slip for net).
values = {"1111": (100, 300, 0.030), "1311": (150, 280, 0.025), "1301": (152, 281, 0.0251),
          "1706": (140, 260, 0.020),  # net falls from 1311 to 1706: the mu_s finding fails for net
          "1636": (200, 270, 0.015), "1308": (120, 300, 0.02)}  # JKR below 1311: fails
with open(os.path.join(d, "sweep_reduced.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for m, (n, g, z) in values.items():
        for s in [0.1, 0.3]:
            w.writerow([m, s, n * s, 1, g, 1, z, 0.001, s, 0.01, 980, 10, 600])


def check(cond, what):
    if not cond:
        print("FAILED: " + what)
        sys.exit(1)


out = os.path.join(d, "validation.md")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
lines = {ln.split("*:")[0].strip("- *"): ln for ln in text.splitlines() if ln.startswith("- *")}
check("**holds**" in lines["1301 and 1311 nearly identical (e^p insensitive)"], "1301/1311 should hold")
mu = lines["larger mu_s^p raises net traction, lowers gross traction and sinkage"]
check("net traction rises: **does not hold**" in mu, "net traction with mu_s should fail")
check("gross traction falls: **holds**" in mu and "sinkage falls: **holds**" in mu, "gross and sinkage should hold")
check("sinkage lower: **holds**" in lines["non-zero mu_r^p (1636) lowers sinkage and raises net traction"], "1636")
check("**does not hold**" in lines["JKR materials over-predict net traction"], "JKR should fail here")
check(os.path.exists(os.path.join(d, "traction_reduced.png")) and os.path.exists(os.path.join(d, "traction_reduced_subset.png")),
      "figures missing")
check("Not run yet: no `docs/validation/sweep_paper.csv`" in text, "missing paper sweep not reported")
check("Not run yet: `tools/convergence`" in text, "missing convergence not reported")
check("Not measured yet: `tools/rig_cost`" in text, "missing rig cost not reported")
with open(os.path.join(d, "rig_cost.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["rig", "scene", "material", "slip", "threads", "clumps", "first_steps_s_per_step", "case_steps",
                "estimate_h", "correction", "corrected_h", "measured_h"])
    w.writerow(["reduced", "scenes/reduced/rig.yaml", "1311", 0.2, 1, 12600, 0.01, 500000, 1.39, 0.5, 0.69, 0.69])
    w.writerow(["paper", "scenes/paper/rig.yaml", "1311", 0.2, 1, 70000, 0.1, 1600000, 44.4, 0.5, 22.2, ""])
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("| paper | `scenes/paper/rig.yaml` | 1311 | 0.2 | 1 | 70000 | 0.1000 | 1600000 | 44.40 | 0.50 | 22.20 | - |"
      in text, "rig cost row")

# Convergence table: a variant 4 % off passes, 6 % off fails.
conv = os.path.join(d, "conv")
for variant, scale in [("base", 1.0), ("deeper", 1.04), ("dt4", 1.06), ("seed2", 0.93)]:
    os.makedirs(os.path.join(conv, variant))
    with open(os.path.join(conv, variant, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        w.writerow(["1311", 0.2, 100 * scale, 1, 200 * scale, 1, 0.02 * scale, 0.001, 0.2, 0.01, 980, 10, 60])
subprocess.check_call([sys.executable, os.path.join(tools, "convergence"), "--report-only", "-o", conv,
                       "--table", os.path.join(d, "convergence")])
rows = {r["variant"]: r for r in csv.DictReader(open(os.path.join(d, "convergence.csv")))}
check(abs(float(rows["deeper"]["net_traction_N_change"]) - 0.04) < 1e-9, "deeper change")
check(rows["deeper"]["within_5pct"] == "yes" and rows["dt4"]["within_5pct"] == "no", "5 % flags")
check(rows["base"]["within_5pct"] == "", "base is not judged")
# A repeat on another bed seed is reported as scatter, not counted as a variant case.
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("Scatter between bed samples (1 repeat of base cases" in text and "net traction 7.0 %" in text, "seed scatter")
check("1 of 2 variant cases move every mean by at most 5 %" in text, "seed repeats are not variant cases")
# With that scatter between beds (5.1 % relative standard deviation of net traction), the 1311 -> 1706
# fall of net traction (-2 N of 30 N, one bed each) is no longer told apart from it, while the
# larger changes stay judged.
lines = {ln.split("*:")[0].strip("- *"): ln for ln in text.splitlines() if ln.startswith("- *")}
mu = lines["larger mu_s^p raises net traction, lowers gross traction and sinkage"]
check("net traction rises: **undecided**" in mu, "a change within the scatter between beds is undecided")
check("sinkage falls: **holds**" in mu, "a change beyond the scatter stays judged")
print("validation report and convergence table: OK")
