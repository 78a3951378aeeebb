#!/usr/bin/python3
"""tools/study_stats.py: the scatter between beds that tools/convergence and tools/validation_report
both use, against numbers worked by hand, and the two tools agreeing on it."""
import os
import sys

tools = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools")
sys.path.insert(0, tools)
import study_tools  # noqa: E402
import study_stats  # noqa: E402


def check(ok, what):
    if not ok:
        sys.exit("FAILED: " + what)


def close(a, b):
    return abs(a - b) <= 1e-12 * max(1.0, abs(b))


# 9, 10, 11: sample sd 1 (their units, whatever the mean's sign).
check(close(study_stats.sample_sd([9, 10, 11]), 1.0), "sample sd of 9, 10, 11")
check(close(study_stats.sample_sd(["-9", "-11"]), 2 ** 0.5), "sample sd of -9, -11 (read from text)")
check(study_stats.sample_sd([5.0]) is None and study_stats.sample_sd([]) is None, "one value has no scatter")

# sd 1 at (1311, 0.2), 50^0.5 at (1311, 0.4) and 3 at (1706, 0.2); 1706 at 0.5 is on one seed only.
groups = {("1311", 0.2): [{"q": 9}, {"q": 10}, {"q": 11}], ("1311", 0.4): [{"q": 20}, {"q": 30}],
          ("1706", 0.2): [{"q": -3}, {"q": 3}, {"q": 0}], ("1706", 0.5): [{"q": 1}]}
s = study_stats.scatter_between_beds(groups, ["q"])["q"]
check(set(s.by_case) == {("1311", 0.2), ("1311", 0.4), ("1706", 0.2)}, "cases on one seed are left out")
check(len(s.by_slip) == 2 and close(s.at(0.2), 3.0), "the largest over materials at a slip stands for all")
check(close(s.at(0.3), 0.5 * (3.0 + 50 ** 0.5)) and close(s.at(0.25), 3.0 + 0.25 * (50 ** 0.5 - 3.0)),
      "linear in slip between the slips repeated")
check(close(s.at(-0.059), 3.0) and close(s.at(0.548), 50 ** 0.5), "held at the nearest repeated slip beyond them")
none = study_stats.scatter_between_beds({("1311", 0.2): [{"q": 1}]}, ["q"])["q"]
check(not none and none.at(0.2) == 0.0, "nothing repeated: no floor")

# Both tools reach the same number through the module.
conv = study_tools.tool_module("convergence")
runs = {"base": {("1311", 0.2): {q: "10" for q, _ in conv.QUANTITIES}},
        "seed2": {("1311", 0.2): {q: "11" for q, _ in conv.QUANTITIES}},
        "dt4": {("1311", 0.2): {q: "50" for q, _ in conv.QUANTITIES}}}
b = conv.bed_scatter(runs)
check(all(close(b[q].at(0.2), 0.5 ** 0.5) for q, _ in conv.QUANTITIES), "convergence: base and seed2 only")

# judge: within the limit at twice u, beyond it by more than twice u, or neither; combine: any 'no'
# wins, all 'yes' needed for 'yes'.
check(study_stats.judge(0.02, 0.01, 0.05) == "yes" and study_stats.judge(-0.02, 0.015, 0.05) == "yes", "within")
check(study_stats.judge(0.02, 0.016, 0.05) == "unresolved", "2 + 2 x 1.6 > 5")
check(study_stats.judge(-0.115, 0.01, 0.10) == "unresolved" and study_stats.judge(-0.125, 0.01, 0.10) == "no", "beyond")
check(study_stats.combine(["yes", "unresolved", "no"]) == "no" and study_stats.combine(["yes", "yes"]) == "yes"
      and study_stats.combine(["yes", "unresolved"]) == "unresolved", "combine")
check(conv.judge(0.06, 0.004) == "no" and conv.judge(0.04, 0.004) == "yes", "convergence judges against 5 %")
# Batch means: blocks of 1s and 3s have means 1 and 3 (sd sqrt 2), so the mean's standard error is
# sqrt(2 / 2) = 1; a remainder past the last whole block is left out; under 2 x blocks records, NaN.
check(study_stats.batch_sem([1.0] * 10 + [3.0] * 10 + [100.0], 2) == 1.0, "batch means of two blocks")
check(study_stats.batch_sem([1.0, 2.0, 3.0], 2) != study_stats.batch_sem([1.0, 2.0, 3.0], 2), "too few records")
print("study_stats: all checks passed")
