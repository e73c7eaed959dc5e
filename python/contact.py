"""Contact measures from a wall-force time series, the same for both models."""

import numpy as np

# The wall force never vanishes exactly (exponential potential), so contact is where it
# exceeds this fraction of its peak. 1e-3 shortens a half-sine pulse by 0.06 %.
CONTACT_FORCE_FRACTION = 1e-3


def contact_interval(time, force, fraction=CONTACT_FORCE_FRACTION):
    """(start, end) of the span where `force` >= fraction * max(force), linearly interpolated.

    time and force are 1-D arrays of the same length; returns times in the units of `time`.
    Brief re-entries (a thermal disk bouncing off the wall twice) count as one contact.
    """
    time = np.asarray(time, dtype=float)
    force = np.asarray(force, dtype=float)
    if time.shape != force.shape or time.ndim != 1 or len(time) < 3:
        raise ValueError("time and force must be 1-D arrays of equal length >= 3")
    peak = force.max()
    if not peak > 0:
        raise ValueError("the wall force never became positive: no contact in this series")
    level = fraction * peak
    above = np.flatnonzero(force >= level)
    first, last = above[0], above[-1]
    return _crossing(time, force, first - 1, first, level), _crossing(time, force, last, last + 1, level)


def _crossing(time, force, i, j, level):
    if i < 0 or j >= len(time):
        return time[max(i, 0)] if i < 0 else time[-1]
    df = force[j] - force[i]
    if df == 0:
        return time[i]
    return time[i] + (level - force[i]) * (time[j] - time[i]) / df


def contact_time(time, force, fraction=CONTACT_FORCE_FRACTION):
    """Duration of contact, in the units of `time`."""
    start, end = contact_interval(time, force, fraction)
    return end - start
