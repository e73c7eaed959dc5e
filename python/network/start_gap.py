"""Where a network disk starts: the gap between its lowest site and the wall (lattice units, d0).

The lowest site starts at the wall's reach, the height where its wall energy V0 exp(-a y) is
`tolerance` m v^2 / 2 (wall_reach), a thermal disk THERMAL_MARGIN sqrt(T) d0 above it with its
sites at rest and their Maxwellian velocities (gap_for); its contact is over once it moves away
with its centre back at its start height.

A start without that flight exists but is off (FREE_RUN_TIME = 0): with FREE_RUN_TIME > 0 (the
deck's -var thermalise) the Maxwellian disk first runs free, without the wall, for that time
(its kinetic temperature settles near T/2 within about 5 sqrt(m/kappa)), and its centre of mass
starts where the deepest dip of its lowest site in that time just touches the reach; the contact
ends where the old start's does. It changes the physics (benchmarks/thermal_start.py, same
seeds): at R = 8 and 0.002-0.005c its mean COR lies 1.2-2.6 standard errors above the old
start's at five of six (v, T) (results/bench/thermal_start.json). The placement follows the
disk's recent dips while its slowest rim modes swing for longer than the free run, so a disk
placed low after a shallow window dips into the wall at once. Ending the contact too once the
lowest site is that excursion above the reach again is worse: at R = 20, T = 0.03, 0.002c the
mean COR fell from 1.04 +- 0.06 to 0.36 +- 0.09 (results/bench/thermal_start_excursion_end.json),
a slow hot disk being still kicked by its rim after it leaves. At low v the flight is not empty.
"""

import math

THERMAL_MARGIN = 3.0  # d0 per sqrt(T/T0): room for the thermal dips (about 2 sqrt(T) d0)
FREE_RUN_TIME = 0.0   # sqrt(m/kappa): off; 10 (twice the time the kinetic temperature takes to settle) biases the COR


def wall_reach(impact_velocity, wall_decay, wall_strength, tolerance):
    """The height (d0) where a site's wall energy V0 exp(-a y) is tolerance * m v^2 / 2 (m = 1)."""
    return math.log(wall_strength / (tolerance * 0.5 * impact_velocity**2)) / wall_decay


def gap_for(impact_velocity, wall_decay, wall_strength, tolerance, temperature=0.0):
    """The start gap (d0): the reach plus THERMAL_MARGIN sqrt(T), so that no thermal dip of a
    disk starting at its rest sites reaches the wall before the impact."""
    return (wall_reach(impact_velocity, wall_decay, wall_strength, tolerance)
            + THERMAL_MARGIN * math.sqrt(temperature))


def approach_steps(temperature, impact_velocity, dt, free_time=None):
    """Steps a thermal disk flies through its THERMAL_MARGIN sqrt(T) of room before it reaches the
    wall's reach, its centre of mass moving at exactly v (its thermal momentum is zero); 0 at
    T = 0 or with a free run (free_time > 0: placed by its measured dips instead)."""
    free_time = FREE_RUN_TIME if free_time is None else free_time
    if temperature <= 0 or free_time > 0:
        return 0.0
    return THERMAL_MARGIN * math.sqrt(temperature) / (impact_velocity * dt)


def free_steps(temperature, dt, every, free_time=None):
    """Steps of a thermal disk's free run: free_time (default FREE_RUN_TIME, read at each call)
    rounded up to whole samples; 0 at T = 0 or for a free time of 0 (the old start)."""
    free_time = FREE_RUN_TIME if free_time is None else free_time
    if temperature <= 0 or free_time <= 0:
        return 0
    return math.ceil(free_time / (dt * every)) * every
