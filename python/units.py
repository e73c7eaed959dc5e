"""Units and conversions, in one place.

Model A works in lattice units: mass point m = 1, spring constant kappa = 1, lattice
constant d0 = 1, k_B = 1. A triangular spring network then has (2D, per unit thickness)

    Young's modulus  Y   = 2 kappa / sqrt(3)
    Poisson ratio    sigma = 1/3
    density          rho = 2 m / (sqrt(3) d0^2)
    sound speed      c   = sqrt(Y / rho) = d0 sqrt(kappa / m) = 1

so velocities in lattice units are already v/c, the lattice time unit sqrt(m/kappa) is
d0/c, and temperature in units of k_B = 1 is already T/T0 with T0 = m c^2 / k_B.

Records report velocity as v/c, time as t c/R, force as F/(Y R), compression as h/R.
"""

import math

LATTICE_YOUNG = 2.0 / math.sqrt(3.0)
LATTICE_POISSON = 1.0 / 3.0
LATTICE_DENSITY = 2.0 / math.sqrt(3.0)
LATTICE_SOUND_SPEED = math.sqrt(LATTICE_YOUNG / LATTICE_DENSITY)

# LAMMPS bond_style harmonic is E = K (r - r0)^2, so K = kappa / 2.
LAMMPS_BOND_K = 0.5

def lattice_time_to_reduced(time, radius, sound_speed=LATTICE_SOUND_SPEED):
    """Lattice time (sqrt(m/kappa)) to t c / R for a disk of `radius` d0 (c: the network's own,
    d0 sqrt(kappa/m); the triangular lattice's by default)."""
    return time * sound_speed / radius


def lattice_force_to_reduced(force, radius, young=LATTICE_YOUNG):
    """Force in kappa d0 to F / (Y R) for a disk of `radius` d0 (Y: the network's own, kappa;
    the triangular lattice's by default)."""
    return force / (young * radius)
