#!/usr/bin/python3
"""tools/validation_report and tools/convergence --report-only on synthetic tables: every Section 5
finding is judged from the numbers (made to hold for some, fail for others), the convergence change
is computed against the base variant, figures are written, and missing inputs are reported."""
import csv
import os
import subprocess
import sys
import tempfile

import fake_result
from fake_result import check

tools = fake_result.TOOLS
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


out = os.path.join(d, "validation.md")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
lines = {ln.split("*:")[0].strip("- *"): ln for ln in text.splitlines() if ln.startswith("- *")}
check("**holds**" in lines["1301 and 1311 nearly identical (e^p insensitive)"], "1301/1311 should hold")
# Net traction that changes sign: 1311 at -100 and +100 N (mean 0), 1301 4 N higher on average. Read
# against 1311's mean magnitude (100 N) that is 4 %, nearly identical; against its mean it would be
# infinite.
d2 = tempfile.mkdtemp(prefix="grit-report-sign-")
with open(os.path.join(d2, "sweep_reduced.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols)
    for m, nets in [("1311", (-100, 100)), ("1301", (-95, 103))]:
        for s, n in zip([-0.059, 0.3], nets):
            w.writerow([m, s, n, 1, 280, 1, 0.025, 0.001, s, 0.01, 980, 10, 600])
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d2, "-o",
                       os.path.join(d2, "validation.md")], stdout=subprocess.DEVNULL)
sign = [ln for ln in open(os.path.join(d2, "validation.md")).read().splitlines()
        if ln.startswith("- *1301 and 1311")][-1]  # the findings' line; the first is the summary's
check("**holds**" in sign and "net_traction_N 4 vs 0 (4.0 %, uncertainty 0.0 %)" in sign,
      "a difference read against the mean magnitude where net traction changes sign")
mu = lines["larger mu_s^p raises net traction, lowers gross traction and sinkage"]
check("net traction rises: **does not hold**" in mu, "net traction with mu_s should fail")
# The summary at the top: slips run per material and each finding's verdicts alone.
summary = text.split("## Summary\n\n")[1].split("\n\n")[0]
check("- Slip sweeps on the reduced rig, the paper's 10 slips run per material: 1111 2, 1311 2, 1301 2, 1706 2, "
      "1636 2, 1308 2." in summary, "summary: slips per material")
check("- *larger mu_s^p raises net traction, lowers gross traction and sinkage*: net traction rises: **does not hold**; "
      "gross traction falls: **holds**; sinkage falls: **holds**." in summary, "summary: verdicts alone")
check("- *JKR materials over-predict net traction*: 1308 above 1311: **does not hold** (2 common slips)." in summary,
      "summary: JKR")
check("- Reduced rig against larger rigs: no variant run yet." in summary, "summary: no convergence table yet")
check("gross traction falls: **holds**" in mu and "sinkage falls: **holds**" in mu, "gross and sinkage should hold")
check("sinkage lower: **holds**" in lines["non-zero mu_r^p (1636) lowers sinkage and raises net traction"], "1636")
check("**does not hold**" in lines["JKR materials over-predict net traction"], "JKR should fail here")
check(os.path.exists(os.path.join(d, "traction_reduced.png")) and os.path.exists(os.path.join(d, "traction_reduced_subset.png")),
      "figures missing")
check("Not run yet: no `docs/validation/sweep_paper.csv`" in text, "missing paper sweep not reported")
check("Not run yet: `tools/convergence`" in text, "missing convergence not reported")
check("Not measured yet: `tools/rig_cost`" in text, "missing rig cost not reported")
# Material checks at two sizes: the report gives the larger column's table and the change.
for suffix, rho, ang in [("", 1774, 24.2), ("_x2", 1916, 29.0)]:
    with open(os.path.join(d, "material_checks%s.csv" % suffix), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["material", "bulk_density_kg_m3", "angle_of_repose_deg", "clumps", "final_kinetic_energy_J",
                    "wall_time_s"])
        w.writerow(["1706", rho, ang, 450, 1e-6, 10])
    with open(os.path.join(d, "material_checks%s.md" % suffix), "w") as f:
        f.write("Generated by `tools/material_checks`.\n\n| material |\n|---|\n| 1706 |\n")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("1706: bulk density +142 kg/m^3, angle +4.8 deg" in text, "size change of the material checks")
with open(os.path.join(d, "beds_reduced.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["material", "bed_seed", "file", "clumps", "bulk_density_kg_m3", "surface_height_m", "flatness_rms_m",
                "kinetic_energy_J", "slope_x", "slope_y"])
    w.writerow(["1301", "", "reduced_gemm1301_x0.6_l5_s1.h5", 12601, 1875.7, 0.2763, 0.023, 0.07967, 0.0006, -0.1312])
    w.writerow(["1311", "", "reduced_gemm1311_x0.6_l5_s1.h5", 12600, 1905, 0.2721, 0.0218, 0.082, "", ""])
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("| 1301 | 1 | 12601 | 1876 | 0.2763 | 0.0230 | 0.0797 | +0.0006 | -0.1312 |" in text, "beds table")
check("| 1311 | 1 | 12600 | 1905 | 0.2721 | 0.0218 | 0.082 | not recorded | not recorded |" in text,
      "beds table: a bed reported before slopes were")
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

# Sinkage against the track: two beds of one case, the paper's sinkage 10 and 12 mm (sd 1.41 mm), the
# track's 11 and 11 mm (sd 0); dt4 on one bed only has no spread to give. 1301 on one bed, 11.1 mm
# against the track: 0.9 % from 1311's 11 mm, with no uncertainty in these tables (no standard
# errors, no scatter left), so within 10 %. The sweep's 1301 and 1311 at slip 0.3 have no track row
# and are left out of that comparison.
with open(os.path.join(d, "track_sinkage.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["variant", "material", "bed_seed", "slip", "bed_file", "surface_height_m", "track_height_m",
                "track_offset_m", "sinkage_m", "track_sinkage_m"])
    w.writerow(["base", "1311", "", "0.1", "a.h5", "0.26", "0.261", "0.001", "0.010", "0.011"])
    w.writerow(["base", "1311", "2", "0.1", "b.h5", "0.26", "0.259", "-0.001", "0.012", "0.011"])
    w.writerow(["dt4_s2", "1311", "", "0.1", "b.h5", "0.26", "0.259", "-0.001", "0.013", "0.012"])
    w.writerow(["base", "1301", "", "0.1", "c.h5", "0.26", "0.26", "0.0", "0.0111", "0.0111"])
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("it is: 1301/1 +0.00, 1311/1 +1.00, 1311/2 -1.00 mm (material, bed seed)." in text, "track offsets per bed")
check("the paper's against the track's: base 1311 at slip 0.1 (2 beds): 1.41 -> 0.00 mm." in text,
      "track sinkage's spread over beds")
check("0.00 mm at slip 0.1): 1301 and 1311 within 10 %: **holds** (0.9 % apart, uncertainty 0.0 %, 1 slip)." in text,
      "the findings' sinkage part on the track sinkage")
check("- The same findings' sinkage parts on the sinkage against the wheel's track: 1301 and 1311 within 10 %: "
      "**holds**." in text, "the summary's line for them")

# Convergence table. Every mean has a 1 % standard error, so with no scatter between beds measured a
# change has u = 1.41 %: 2 % off is shown within 5 % (2 + 2u <= 5), 10 % off beyond it.
conv = os.path.join(d, "conv")
sem_cols = ["net_traction_sem_N", "gross_traction_sem_N", "sinkage_sem_m"]


def fake_variant(variant, scale):
    os.makedirs(os.path.join(conv, variant))
    with open(os.path.join(conv, variant, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols + sem_cols)
        w.writerow(["1311", 0.2, 100 * scale, 1, 200 * scale, 1, 0.02 * scale, 0.001, 0.2, 0.01, 980, 10, 60,
                    1.0, 2.0, 0.0002])


# The track sinkage of the base run and dt2 (1311, slip 0.2): dt2 1 % deeper against its track. With
# the windows' 0.2 mm standard errors and no track scatter measured, u = 1.41 %: within 5 %.
track_table = os.path.join(d, "conv_track.csv")
with open(track_table, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["variant", "material", "bed_seed", "slip", "bed_file", "surface_height_m", "track_height_m",
                "track_offset_m", "sinkage_m", "track_sinkage_m"])
    w.writerow(["base", "1311", "", "0.2", "a.h5", "0.26", "0.26", "0", "0.02", "0.020"])
    w.writerow(["dt2", "1311", "", "0.2", "a.h5", "0.26", "0.26", "0", "0.0204", "0.0202"])


def convergence_rows():
    subprocess.check_call([sys.executable, os.path.join(tools, "convergence"), "--report-only", "-o", conv,
                           "--table", os.path.join(d, "convergence"), "--track", track_table],
                          stdout=subprocess.DEVNULL)
    return {r["variant"]: r for r in csv.DictReader(open(os.path.join(d, "convergence.csv")))}


# No runs under -o (a new checkout): the table already there is not replaced by an empty one.
with open(os.path.join(d, "convergence.csv"), "w") as f:
    f.write("committed\n")
r = subprocess.run([sys.executable, os.path.join(tools, "convergence"), "--report-only", "-o", conv,
                    "--table", os.path.join(d, "convergence")], capture_output=True)
check(r.returncode != 0 and b"no runs under" in r.stderr and open(os.path.join(d, "convergence.csv")).read() ==
      "committed\n", "an empty folder of runs leaves the committed table alone")
for variant, scale in [("base", 1.0), ("dt2", 1.02), ("dt4", 1.10)]:
    fake_variant(variant, scale)
rows = convergence_rows()
check(abs(float(rows["dt2"]["net_traction_N_change_u"]) - 2 ** 0.5 / 100) < 1e-4, "window-only uncertainty")
check(rows["dt2"]["within_5pct"] == "yes" and rows["dt4"]["within_5pct"] == "no", "5 % flags")
check(rows["base"]["within_5pct"] == "", "base is not judged")
check(rows["dt2"]["sinkage_track_change"] == "0.0100" and rows["dt2"]["sinkage_track_change_u"] == "0.0141"
      and rows["dt2"]["sinkage_track_within_5pct"] == "yes", "dt2's sinkage against the track")
check(rows["dt4"]["sinkage_track_change"] == "" and rows["base"]["sinkage_track_change"] == "",
      "no track row, no track change; base is not a change")
# A repeat on seed 2 measures the scatter between beds (sd 7 / sqrt 2 N of net traction at 100 and 93
# N). From then on every mean carries it, in newtons, on its own bed (deeper) or on the base run's
# (dt2): two runs on one bed are nearly independent samples, so dt2's 2 % is no longer shown within
# 5 %. Each change's u is then sqrt(2) x 4.95 N over the base's 100 N: 7 %.
for variant, scale in [("deeper", 1.04), ("seed2", 0.93), ("dt4_s2", 0.93 * 1.09)]:
    fake_variant(variant, scale)
rows = convergence_rows()
check(abs(float(rows["deeper"]["net_traction_N_change"]) - 0.04) < 1e-9, "deeper change")
check(rows["deeper"]["within_5pct"] == "unresolved", "a change within twice its uncertainty of 5 % is unresolved")
check(abs(float(rows["deeper"]["net_traction_N_change_u"]) - 0.07) < 1e-4, "own bed carries the scatter between beds")
check(abs(float(rows["dt2"]["net_traction_N_change_u"]) - 0.07) < 1e-4 and rows["dt2"]["within_5pct"] == "unresolved",
      "the base run's bed carries it too")
# What the bar would take: deeper's one case needs (2 x 7 % / 5 %)^2 -> 8 pairs. With one material at
# one slip there are not three slips of two materials to choose from, so nothing is chosen.
bar_rows = list(csv.DictReader(open(os.path.join(d, "convergence_bar.csv"))))
check([(r["family"], r["source"], r["pairs"], r["chosen"]) for r in bar_rows] == [("deeper", "measured", "8", "no")],
      "the bar's table: a case run is measured")
check("What the issue's bar" not in open(os.path.join(d, "convergence.md")).read(), "no route to the bar, no section")
# The bar's route on its own. Base runs of 1311 and 1706 with every mean 100 and no standard error,
# and a scatter between beds of 4 at every slip: a pair's u is sqrt(2) x 4 %, which needs
# (2 x 5.66 % / 5 %)^2 = 5.1 -> 6 pairs. deeper ran 1311 at slip 0.1 (u 2.5 %: one pair; its run and
# the base run 0.5 h each), so a predicted pair costs twice the base run's wall time: 1311 at 0.2
# (0.5 h) 6, at 0.4 (1 h) 12, at 0.548 (10 h) 120 core-hours, 1706 at each of 0.1, 0.2, 0.4 6. The
# cheapest route: 1311 at 0.1, 0.2, 0.4 (1 + 6 + 12) and 1706 (18), 37. 'window' shares the longer
# bin's runs: its case at the larger of the two needs ((2 x 10 % / 5 %)^2 = 16 pairs), 16 + 6 + 12 +
# 18 = 52.
sys.path.insert(0, tools)
import study_tools  # noqa: E402
import study_stats  # noqa: E402
bar = study_tools.tool_module("convergence")


def bar_line(v, mat, slip, u, hours):
    """A convergence.csv row on bed seed 1 whose run took `hours` / 2 (the pair's other half is the
    base run's, given the same)."""
    return dict({q + "_change_u": str(u) for q, _ in bar.QUANTITIES}, variant=v, bed_seed="1", material=mat,
                slip=slip, within_5pct="" if v == "base" else "unresolved", wall_time_s=str(hours * 1800))


lines = [bar_line("base", "1311", "0.1", 0, 1), bar_line("deeper", "1311", "0.1", 0.025, 1),
         bar_line("longer", "1311", "0.1", 0.05, 1), bar_line("window", "1311", "0.1", 0.1, 1),
         bar_line("dt4", "1311", "0.1", 0.5, 1)]
base_runs = {}
for mat, slip, wall in [("1311", 0.1, 1800), ("1311", 0.2, 1800), ("1311", 0.4, 3600), ("1311", 0.548, 36000),
                        ("1706", 0.1, 1800), ("1706", 0.2, 1800), ("1706", 0.4, 1800)]:
    base_runs[(mat, slip)] = dict({q: "100" for q, _ in bar.QUANTITIES}, **{bar.SEM[q]: "0" for q, _ in bar.QUANTITIES},
                                  wall_time_s=str(wall))
floor = {q: study_stats.BedScatter({("1311", 0.2): 4.0}) for q, _ in bar.QUANTITIES}
cost, totals, missing = bar.bar_cost(lines, base_runs, floor)
check(abs(totals["deeper"] - 37) < 1e-9, "the bar: the cheapest three slips of the cheapest two materials")
check(abs(totals["longer"] - 52) < 1e-9, "window and longer share runs, at the larger need")
chosen = {(c["family"], c["material"], c["slip"]) for c in cost if c["chosen"] == "yes"}
check(("deeper", "1311", "0.548") not in chosen and len(chosen) == 12, "the dear slip is left out")
check([c["pairs"] for c in cost if c["family"] == "longer" and c["source"] == "measured"] == [16] and
      all(c["pairs"] == 6 for c in cost if c["source"] == "predicted"), "measured and predicted needs")
check(missing == [] and all(c["family"] != "dt4" for c in cost), "only the bar's variants count")
check(bar.bar_cost(lines[:2], base_runs, floor)[2] == ["longer"], "a family with no case run is named")
# One material with slips enough is no route: nothing is chosen and nothing is summed.
only_1311 = {k: v for k, v in base_runs.items() if k[0] == "1311"}
one = bar.bar_cost(lines[:2], only_1311, floor)
check(not any(c["chosen"] == "yes" for c in one[0]) and one[1] == {}, "no route with one material")
# Half the sinkage: its u doubles to 11.3 % and needs (2 x 11.3 % / 5 %)^2 = 20.5 -> 21 pairs, the most.
base_runs[("1706", 0.4)]["sinkage_m"] = "50"
worst = [c for c in bar.bar_cost(lines[:2], base_runs, floor)[0] if (c["material"], c["slip"]) == ("1706", "0.4")]
check([(c["pairs"], c["driven_by"]) for c in worst] == [(21, "sinkage_m")], "the quantity that needs the most")
with open(os.path.join(d, "convergence_bar.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=bar.BAR_HEADER)
    w.writeheader()
    w.writerows(cost)
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
check("is not met yet; at the scatter seen so far its cheapest route would take about 89 core-hours (2 days of two "
      "cores)." in open(out).read(), "the summary's cost of the bar")
# dt4 on seed 2 is paired with the base rig on seed 2, not seed 1.
check(abs(float(rows["dt4_s2"]["net_traction_N_change"]) - 0.09) < 1e-9 and rows["dt4_s2"]["bed_seed"] == "2",
      "paired with the same seed")
paired = list(csv.DictReader(open(os.path.join(d, "convergence_paired.csv"))))
check(len(paired) == 1 and paired[0]["variant"] == "dt4" and paired[0]["seeds"] == "1,2", "paired row")
check(abs(float(paired[0]["net_traction_N_change"]) - 0.095) < 1e-9 and paired[0]["within_5pct"] == "unresolved",
      "paired mean change, within twice its uncertainty of 5 %")
# Seeds it would take at least: (2 sigma / 5 %)^2 with sigma = u sqrt(2) for two seeds.
need = (2 * float(paired[0]["net_traction_N_change_u"]) * 2 ** 0.5 / 0.05) ** 2
check(abs(int(paired[0]["net_traction_N_pairs_needed"]) - need) <= 1 and need > 2, "pairs needed")
# The base rig's seed 3 as tools/sweep --seeds 3 leaves it: a row of OUT/base/cases.csv (bed_seed 3)
# beside seed 1's (bed_seed empty), read as variant seed3 and paired with nothing else.
with open(os.path.join(conv, "base", "cases.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(cols + sem_cols + ["simulated_time_s", "seeds", "bed_seed"])
    for seed, scale in [("", 1.0), ("3", 1.07)]:
        w.writerow(["1311", 0.2, 100 * scale, 1, 200 * scale, 1, 0.02 * scale, 0.001, 0.2, 0.01, 980, 10, 60,
                    1.0, 2.0, 0.0002, 10.0, 1, seed])
rows = convergence_rows()
check(rows["seed3"]["bed_seed"] == "3" and abs(float(rows["seed3"]["net_traction_N"]) - 107) < 1e-9,
      "the base rig's seed 3 read from OUT/base/cases.csv")
check(abs(float(rows["base"]["net_traction_N"]) - 100) < 1e-9, "seed 1 is the case outside a seed folder")
os.remove(os.path.join(conv, "base", "cases.csv"))
rows = convergence_rows()
# A repeat on another bed seed is reported as scatter, not counted as a variant case.
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
text = open(out).read()
check("the largest change of each mean against the seed-1 run): at slip 0.2 (1 repeat): net traction 7.0 % (7.0 N), "
      "gross traction 7.0 % (14.0 N), sinkage 7.0 % (1.40 mm)." in text, "seed scatter")
check("Of 4 variant runs, 0 are shown to move every mean by at most 5 %, 0 to move some mean by more, and 4 are "
      "unresolved" in text, "seed repeats are not variant cases")
check("- Reduced rig against larger rigs: 0 of 4 variant runs shown within 5 %, 0 beyond, 4 unresolved; the issue's "
      "bar (two materials, three slips, depth, length and window) is not met yet." in text, "summary: convergence")
# With that scatter between beds (4.95 N of net traction, held at every slip), the 1311 -> 1706
# fall of net traction (-2 N of 30 N, one bed each) is no longer told apart from it, while the
# larger changes stay judged.
check("(the standard deviation over the seeds of the repeated cases of the convergence table, the largest over "
      "materials at a slip: at slip 0.2: net traction 4.9 N, gross traction 9.9 N, sinkage 0.99 mm;" in text,
      "the floor's values in the findings' text")
lines = {ln.split("*:")[0].strip("- *"): ln for ln in text.splitlines() if ln.startswith("- *")}
mu = lines["larger mu_s^p raises net traction, lowers gross traction and sinkage"]
check("net traction rises: **undecided**" in mu, "a change within the scatter between beds is undecided")
check("sinkage falls: **holds**" in mu, "a change beyond the scatter stays judged")
# 1301 and 1311 1.3 % apart: within 10 % at no scatter (above), undecided once each carries the scatter
# between beds (2u about 11 % of their sinkage: sqrt(2) x 0.99 mm of 25 mm); 1301's net traction
# twice 1311's fails (below).
check("**undecided** (within 10 % not shown" in lines["1301 and 1311 nearly identical (e^p insensitive)"],
      "1301/1311 within the scatter")
# An archive folder (with ABOUT.md) is listed with what it holds; a report made from it says so at the top.
os.makedirs(os.path.join(d, "old_runs"))
with open(os.path.join(d, "old_runs", "ABOUT.md"), "w") as f:
    f.write("Runs from before the change.\n")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
check("- [old_runs](validation_old_runs.md): Runs from before the change." in open(out).read(), "archive listed")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", os.path.join(d, "old_runs"),
                       "-o", os.path.join(d, "validation_old_runs.md")])
check("**Earlier runs, kept apart.** Runs from before the change." in open(os.path.join(d, "validation_old_runs.md")).read(),
      "archive report says what it is")
rows = list(csv.DictReader(open(os.path.join(d, "sweep_reduced.csv"))))
with open(os.path.join(d, "sweep_reduced.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=cols)
    w.writeheader()
    for r in rows:
        if r["material"] == "1301":
            r["net_traction_N"] = 2 * float(r["net_traction_N"])
        w.writerow(r)
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out])
lines = {ln.split("*:")[0].strip("- *"): ln for ln in open(out).read().splitlines() if ln.startswith("- *")}
check("**does not hold**" in lines["1301 and 1311 nearly identical (e^p insensitive)"], "1301 twice 1311 fails")
# The further statements of Section 5, on a table with low (-0.059, 0.1) and high (0.4, 0.548) slips
# and no uncertainties (no standard errors, no scatter between beds), so any difference decides.
# Net traction (low, high), sinkage (low, high), gross traction (low, high) per material:
#  - 1311 minus 1111: 10 N low, 50 N high, so the rise grows with slip;
#  - at the top slips 1706 (157.5 N) is 5 % above 1311 (150 N) and 4.3 % above 1301 (151 N);
#  - every pair has higher net traction with lower sinkage, except 1311/1301: 1301 is 1 N higher and
#    1 mm deeper;
#  - 1636's gross traction at the high slips is 10 N below 1706's;
#  - 1706 minus 1636 sinkage: 5 mm low, 15 mm high.
d3 = tempfile.mkdtemp(prefix="grit-report-further-")
table = {"1111": ((10, 100), (0.030, 0.030), (300, 300)), "1311": ((20, 150), (0.025, 0.025), (280, 280)),
         "1301": ((21, 151), (0.026, 0.026), (281, 281)), "1706": ((25, 157.5), (0.020, 0.020), (260, 260)),
         "1636": ((40, 200), (0.015, 0.005), (270, 250))}


def further_lines(rows):
    with open(os.path.join(d3, "sweep_reduced.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for m, (n, z, g) in rows.items():
            for s in [-0.059, 0.1, 0.4, 0.548]:
                k = int(s >= 0.4)
                w.writerow([m, s, n[k], 1, g[k], 1, z[k], 0.001, s, 0.01, 980, 10, 600])
    subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d3, "-o",
                           os.path.join(d3, "validation.md")], stdout=subprocess.DEVNULL)
    found = [ln for ln in open(os.path.join(d3, "validation.md")).read().splitlines() if ln.startswith("- *(5.")]
    return {ln.split("*:")[0].strip("- *"): ln for ln in found[len(found) // 2:]}, found[:len(found) // 2]


further, short = further_lines(table)
check(len(further) == 5 and len(short) == 5, "five further statements, in the summary and in the sweep section")
rise = further["(5.3) the rise of net traction from 1111 to 1311 (larger mu_s^p) is larger at larger slips"]
check("**holds**: 1311 minus 1111 is 50.0 N over slips from 0.4 (2 slips) and 10.0 N over slips up to 0.1 (2 slips)"
      in rise, "the rise of net traction with mu_s grows with slip")
close = further["(5.3) at the two largest slips 1706's net traction is close to 1301's and 1311's"]
check("**holds**: 1706 157.5 vs 1311 150.0 N (5.0 %, uncertainty 0.0 %, 1 slip); 1706 157.5 vs 1301 151.0 N (4.3 %"
      in close, "1706 close to 1311 and 1301 at the top slips (only 0.548 is at or above 0.45)")
corr = further["(5.3) across materials, higher net traction goes with lower sinkage"]
check("**does not hold**" in corr and "9 agree" in corr and "1 do not (1311/1301)" in corr and
      "0 pairs are undecided" in corr, "one pair of materials against the correlation")
check("**holds**: 250.0 vs 260.0 N over 2 slips from 0.4" in
      further["(5.4) 1636 (mu_r^p 0.05) has lower gross traction than 1706 at high slips"], "1636's gross traction")
check("**holds**: 1706 minus 1636 is 15.00 mm over slips from 0.4 (2 slips) and 5.00 mm over slips up to 0.1" in
      further["(5.5) 1636's sinkage falls further below 1706's at large slips"], "1636's sinkage gap grows")
check("- *(5.4) 1636 (mu_r^p 0.05) has lower gross traction than 1706 at high slips*: **holds**." in short,
      "the summary's verdict alone")
# The other way round: 1706 20 % above both at the top slips, 1636's gross traction above 1706's, the
# sinkage gap shrinking and the rise of net traction falling with slip; and 1301 no longer against
# the correlation.
table.update({"1311": ((70, 150), (0.025, 0.025), (280, 280)), "1301": ((21, 150), (0.025, 0.025), (281, 281)),
              "1706": ((65, 180), (0.020, 0.020), (260, 240)), "1636": ((80, 200), (0.005, 0.015), (270, 250))})
further, _ = further_lines(table)
check("**does not hold**" in further["(5.3) the rise of net traction from 1111 to 1311 (larger mu_s^p) is larger at "
                                     "larger slips"], "a rise that falls with slip")
check("**does not hold**: 1706 180.0 vs 1311 150.0 N (20.0 %" in
      further["(5.3) at the two largest slips 1706's net traction is close to 1301's and 1311's"], "1706 20 % above")
check("**does not hold**" in further["(5.4) 1636 (mu_r^p 0.05) has lower gross traction than 1706 at high slips"],
      "1636's gross traction above 1706's")
check("**does not hold**" in further["(5.5) 1636's sinkage falls further below 1706's at large slips"],
      "a sinkage gap that shrinks")
corr = further["(5.3) across materials, higher net traction goes with lower sinkage"]
check(corr.startswith("- *(5.3) across materials, higher net traction goes with lower sinkage*: **holds**: ") and
      "9 agree" in corr and "and 0 do not; 1 pair is undecided in one or both" in corr,
      "1311/1301 (equal sinkage) undecided, the other nine agree")
# The first table has slips 0.1 and 0.3 only: no high group.
check("- *(5.3) the rise of net traction from 1111 to 1311 (larger mu_s^p) is larger at larger slips*: not run yet."
      in open(out).read(), "no slips from 0.4: not run yet")
# The Fig. 5 case's series: tools/plot_timeseries.py --csv keeps a run's series and means as a table,
# and the report draws the figure again from that table alone.
import numpy as np  # noqa: E402
res = os.path.join(d, "fig5_result.h5")
t = np.linspace(0.0, 12.0, 200)
fake_result.write(res, "finished", {"wheel_x": -0.4 + 0.05 * t, "time": t, "net_traction": 280 + np.sin(t),
                                    "sinkage": np.full(200, 0.0087)}, (-0.25, 0.25))
series = os.path.join(d, "timeseries_1636_0.458.csv")
subprocess.check_call([sys.executable, os.path.join(tools, "plot_timeseries.py"), res, "--time", "--csv", series, "-o",
                       os.path.join(d, "fig5_direct.png")], stdout=subprocess.DEVNULL)
kept = open(series).read()
check("# window: wheel_x in [-0.25, 0.25] m" in kept and "# mean net_traction: 1\n" in kept and
      "%.17g" % (280 + np.sin(t[1])) in kept, "the series and the summary's means kept to 17 digits")
subprocess.check_call([sys.executable, os.path.join(tools, "validation_report"), "--dir", d, "-o", out],
                      stdout=subprocess.DEVNULL)
check("as the paper's Fig. 5 shows them (1636 at slip 0.458" in open(out).read() and
      os.path.getsize(os.path.join(d, "timeseries_1636_0.458.png")) > 1000, "the Fig. 5-like figure from the table")
with open(series, "w") as f:
    f.write("# source: x\ntime,wheel_x\n0,0\n")
p = subprocess.run([sys.executable, os.path.join(tools, "plot_timeseries.py"), series, "-o", os.path.join(d, "x.png")],
                   capture_output=True, text=True)
check(p.returncode != 0 and "missing column(s) net_traction" in p.stderr and "Traceback" not in p.stderr,
      "a table without the columns is refused naming them")
os.remove(series)
print("validation report and convergence table: OK")
