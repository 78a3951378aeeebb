"""Statistics the study's tools share, so that a number such as the scatter between beds is worked
out one way only.

relative_sd(values): the sample standard deviation of `values` over the magnitude of their mean
(dimensionless), or None for fewer than two values.
scatter_between_beds(groups): per case, the relative standard deviation of a mean over bed seeds.
judge(change, u, limit), combine(verdicts): whether a relative change is within a limit beyond doubt.
"""


def relative_sd(values):
    """Sample standard deviation over |mean| (dimensionless); None where fewer than two values."""
    x = [float(v) for v in values]
    if len(x) < 2:
        return None
    m = sum(x) / len(x)
    return (sum((y - m) ** 2 for y in x) / (len(x) - 1)) ** 0.5 / max(abs(m), 1e-12)


def scatter_between_beds(groups, quantities):
    """groups: case key -> rows (dicts) of the base rig's runs of that case, one per bed seed.
    Returns quantity -> {case key: relative standard deviation over the seeds, None: the largest of
    them}; cases run on one seed only are left out, and a quantity with no repeated case maps to {}.
    The largest stands in for cases not repeated: one bed's mean is one sample of that scatter."""
    out = {}
    for q in quantities:
        d = {}
        for key, rows in groups.items():
            s = relative_sd(r[q] for r in rows)
            if s is not None:
                d[key] = s
        if d:
            d[None] = max(d.values())
        out[q] = d
    return out


def judge(change, u, limit):
    """A relative change with standard uncertainty u against a limit (all dimensionless): 'yes'
    where it is within the limit even at twice u, 'no' where it exceeds the limit by more than
    twice u, 'unresolved' otherwise."""
    if abs(change) + 2 * u <= limit:
        return "yes"
    if abs(change) - 2 * u > limit:
        return "no"
    return "unresolved"


def combine(verdicts):
    """One verdict for several quantities: 'no' if any is, 'yes' if all are, else 'unresolved'."""
    return "no" if "no" in verdicts else ("yes" if all(x == "yes" for x in verdicts) else "unresolved")
