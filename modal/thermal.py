"""Initial internal motion of model B at temperature T.

Temperature mapping: the records give T/T0 with T0 = m c^2 / k_B, m one mass point of the
model A disk. For model B we take the model A disk of the paper (R = 20 d0, 1459 points) as
the same disk: m = M / MODEL_A_POINTS, so k_B T = (T/T0) M c^2 / 1459 (M = pi, c = 1).

Each mode gets exactly k_B T (kinetic plus elastic: equipartition, as in the seed) with a
random phase theta uniform in [0, 2 pi) (this includes the seed's random sign):
Q = A cos theta, P = -M_m omega A sin theta, A = sqrt(2 k_B T / (M_m omega^2)).
The random numbers come from numpy.random.default_rng(seed).
"""

import numpy as np

MODEL_A_POINTS = 1459  # T0 = m c^2/k_B for model B takes m = M / 1459 (the paper's R = 20 d0 lattice disk)


def thermal_energy(temperature, disk_mass, points=MODEL_A_POINTS):
    """k_B T in units of M c^2 / points: the energy each mode gets (Y R^2 with c = 1)."""
    return temperature * disk_mass / points


def thermal_modes(temperature, system, seed, points=MODEL_A_POINTS):
    """(Q, P) with every mode at energy k_B T and a random phase; zeros at T = 0."""
    modes = system.modes
    if temperature == 0:
        return np.zeros(modes), np.zeros(modes)
    energy = thermal_energy(temperature, system.mass, points)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, modes)
    amplitude = np.sqrt(2.0 * energy / (system.modal_mass * system.omega**2))
    return amplitude * np.cos(phase), -system.modal_mass * system.omega * amplitude * np.sin(phase)
