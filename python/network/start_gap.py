"""Where a network disk starts: the gap between its lowest site and the wall (lattice units, d0)."""

import math

THERMAL_MARGIN = 3.0  # d0 per sqrt(T/T0); a rim point's thermal dips reach about 2 sqrt(T) d0


def gap_for(impact_velocity, wall_decay, wall_strength, tolerance, temperature=0.0):
    """Start gap g (d0): V0 exp(-a g) = tolerance * m v^2 / 2 per mass point (m = 1), plus
    THERMAL_MARGIN sqrt(T) so that no thermal excursion reaches the wall before the impact."""
    return (math.log(wall_strength / (tolerance * 0.5 * impact_velocity**2)) / wall_decay
            + THERMAL_MARGIN * math.sqrt(temperature))
