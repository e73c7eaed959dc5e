"""Where a network disk starts: the gap between its lowest site and the wall (lattice units, d0).

At T = 0 the lowest site starts at the wall's reach, the height where its wall energy
V0 exp(-a y) is `tolerance` m v^2 / 2 (gap_for). A thermal disk first runs free, without the
wall and without flight, for FREE_RUN_TIME: its kinetic temperature settles near T/2 within
about 5 sqrt(m/kappa) (R = 20, T/T0 = 0.01-0.05, benchmarks/thermal_start.py), and the deepest
dip of its lowest site below the rest lattice in that time is its excursion. Its centre of mass
then starts where that dip would just touch the reach, and its contact is over once its lowest
site is out of the reach by the excursion again and it moves away. THERMAL_MARGIN is the start
this replaced (sites at rest, the lowest 3 sqrt(T) above the reach, over when the centre of mass
is back at its start height); the deck keeps it as `-var thermalise 0` for comparison.
"""

import math

THERMAL_MARGIN = 3.0  # d0 per sqrt(T/T0): the old start's room for the thermal dips (about 2 sqrt(T) d0)
FREE_RUN_TIME = 10.0  # sqrt(m/kappa): twice the time the kinetic temperature takes to settle near T/2


def wall_reach(impact_velocity, wall_decay, wall_strength, tolerance):
    """The height (d0) where a site's wall energy V0 exp(-a y) is tolerance * m v^2 / 2 (m = 1)."""
    return math.log(wall_strength / (tolerance * 0.5 * impact_velocity**2)) / wall_decay


def gap_for(impact_velocity, wall_decay, wall_strength, tolerance, temperature=0.0):
    """The old start gap (d0): the reach plus THERMAL_MARGIN sqrt(T), so that no thermal dip of a
    disk starting at its rest sites reaches the wall before the impact."""
    return (wall_reach(impact_velocity, wall_decay, wall_strength, tolerance)
            + THERMAL_MARGIN * math.sqrt(temperature))


def free_steps(temperature, dt, every, free_time=None):
    """Steps of a thermal disk's free run: free_time (default FREE_RUN_TIME, read at each call)
    rounded up to whole samples; 0 at T = 0 or for a free time of 0 (the old start)."""
    free_time = FREE_RUN_TIME if free_time is None else free_time
    if temperature <= 0 or free_time <= 0:
        return 0
    return math.ceil(free_time / (dt * every)) * every
