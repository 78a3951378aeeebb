"""Statistics the study's tools share, so that a number such as the scatter between beds is worked
out one way only.

sample_sd(values): the sample standard deviation of `values` (their units), or None for fewer than two.
scatter_between_beds(groups): per quantity, the scatter of a mean over bed seeds (a BedScatter: the
standard deviation, in the quantity's units, at the slips repeated and carried to any other slip).
judge(change, u, limit), combine(verdicts): whether a relative change is within a limit beyond doubt.
batch_sem(values, blocks): the standard error of a mean of correlated consecutive records.
"""


def batch_sem(values, blocks):
    """Standard error of the mean of consecutive records by batch means (`blocks` blocks of equal
    length, the remainder left out), which allows for the records' correlation over less than a
    block; NaN where there are fewer than 2 x blocks records."""
    if len(values) < 2 * blocks:
        return float("nan")
    n = len(values) // blocks
    means = [sum(values[b * n:(b + 1) * n]) / n for b in range(blocks)]
    mu = sum(means) / blocks
    var = sum((m - mu) ** 2 for m in means) / (blocks - 1)
    return (var / blocks) ** 0.5


def sample_sd(values):
    """Sample standard deviation of values (numbers or their text), in their units; None where fewer
    than two."""
    x = [float(v) for v in values]
    if len(x) < 2:
        return None
    m = sum(x) / len(x)
    return (sum((y - m) ** 2 for y in x) / (len(x) - 1)) ** 0.5


class BedScatter:
    """The scatter between equally valid beds of one quantity: the standard deviation of a case's
    mean over bed seeds, in the quantity's units (N or m), measured at the slips some case was
    repeated at and carried to any slip.

    It is taken in the quantity's units, not in proportion to the mean: over three beds, net traction
    scattered by 22.6 N at slip 0 (mean -47 N), 19.5 N at 0.2 and 4.5 N at 0.548 (1311, 1706), where
    a floor in proportion to the mean, measured at 0.2, gave 3.9 N at slip 0 and vanished where net
    traction crosses zero (docs/decisions/0011-study-statistics.md). At a slip repeated on several
    materials the largest stands for all of them: three seeds give a standard deviation known only to
    within about a factor of two. Between repeated slips it is interpolated linearly in slip, and
    beyond them held at the nearest one's."""

    def __init__(self, by_case):
        self.by_case = dict(by_case)  # (material, slip) -> standard deviation
        by_slip = {}
        for (_, slip), sd in self.by_case.items():
            by_slip[float(slip)] = max(sd, by_slip.get(float(slip), 0.0))
        self.by_slip = sorted(by_slip.items())

    def __bool__(self):
        return bool(self.by_slip)

    def at(self, slip):
        """The standard deviation carried to `slip`; 0 where nothing was repeated."""
        pts, x = self.by_slip, float(slip)
        if not pts:
            return 0.0
        if x <= pts[0][0]:
            return pts[0][1]
        for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
            if x <= x1:
                return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
        return pts[-1][1]


def scatter_between_beds(groups, quantities):
    """groups: (material, slip) -> rows (dicts) of the base rig's runs of that case, one per bed seed.
    Returns quantity -> BedScatter of the cases run on more than one seed (empty where none was)."""
    out = {}
    for q in quantities:
        d = {}
        for key, rows in groups.items():
            s = sample_sd(r[q] for r in rows)
            if s is not None:
                d[key] = s
        out[q] = BedScatter(d)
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
