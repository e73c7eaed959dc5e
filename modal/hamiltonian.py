"""Model B's Hamiltonian, its pieces and their forces, as small pure functions.

Coordinates: y0 (centre-of-mass height, R), p0 (its momentum), mode coordinates Q (R) and
momenta P. Units R = c = 1 with rho = Y = 1: M = pi, energies in Y R^2 per unit thickness.

    H = p0^2 / (2 M) + sum_m [P_m^2 / (2 M_m) + M_m omega_m^2 Q_m^2 / 2]
        + V0 int_{-pi/2}^{pi/2} exp(-a y(phi)) dphi

with M_m the modal mass (modes.py), y(phi) the rim height (rim.py). The wall force on the
disk is F = -dV/dy0 = a V (the wall energy V only depends on y0 through exp(-a y0)).
"""

from dataclasses import dataclass
import math
from typing import NamedTuple

import numpy as np

from . import rim

DENSITY = 1.0   # rho, so that with c = 1 also Y = 1
YOUNG = 1.0


class State(NamedTuple):
    """Phase-space point: y0, p0 (floats) and mode coordinates q, momenta p (arrays)."""

    y0: float
    p0: float
    q: np.ndarray
    p: np.ndarray


@dataclass(frozen=True)
class ModalSystem:
    """Everything the equations of motion need; build with `build_system`.

    mass (M), radius (R), omega and modal_mass per mode, coupling T (harmonics x modes,
    rim.harmonic_coupling), rim_radial C per mode, quadrature (rim.RimQuadrature),
    wall_decay a (1/R), wall_strength V0 (Y R^2 per radian); for wall_forces, T with the
    constants of the exponent and of the force folded in: exponent_coupling = a T and
    force_coupling = -a V0 w T^T (modes x harmonics, w the quadrature weight).
    """

    mass: float
    radius: float
    omega: np.ndarray
    modal_mass: np.ndarray
    coupling: np.ndarray
    exponent_coupling: np.ndarray
    force_coupling: np.ndarray
    rim_radial: np.ndarray
    quadrature: rim.RimQuadrature
    wall_decay: float
    wall_strength: float

    @property
    def modes(self):
        return len(self.omega)


def disk_mass(radius=1.0):
    """M = rho pi R^2 (per unit thickness)."""
    return DENSITY * math.pi * radius**2


def build_system(table, wall_decay, wall_strength, half_width, spacing=None, radius=1.0):
    """The ModalSystem of a mode table with the wall (a, V0) and a quadrature window (rad).

    spacing: quadrature spacing (rad); None takes rim.default_spacing.
    """
    mass = disk_mass(radius)
    coupling = rim.harmonic_coupling(table)
    if spacing is None:
        spacing = rim.default_spacing(wall_decay, coupling.shape[0], radius)
    quadrature = rim.rim_quadrature(half_width, coupling.shape[0], spacing)
    wall_decay, wall_strength = float(wall_decay), float(wall_strength)
    return ModalSystem(
        mass=mass, radius=radius, omega=np.asarray(table.omega, float),
        modal_mass=mass * np.asarray(table.mass_factor, float), coupling=coupling,
        exponent_coupling=wall_decay * coupling,
        force_coupling=np.ascontiguousarray(-(wall_decay * wall_strength * quadrature.weight) * coupling.T),
        rim_radial=np.asarray(table.rim_radial, float), quadrature=quadrature,
        wall_decay=wall_decay, wall_strength=wall_strength)


def rim_harmonics(q, system):
    """Cosine coefficients c_j of R cos phi + (deformation): y(phi) = y0 - sum_j c_j cos j phi."""
    c = system.coupling @ q
    c[1] += system.radius
    return c


def rim_height(y0, q, system):
    """y(phi) at the quadrature points (R)."""
    return y0 - system.quadrature.cosines @ rim_harmonics(q, system)


def rim_indentation(q, system):
    """-u_r(R, phi = 0): how far the contact point has moved towards the centre (R)."""
    return -float(system.rim_radial @ q)


def wall_energy(y0, q, system):
    """V0 int exp(-a y(phi)) dphi over the window (Y R^2)."""
    density = np.exp(-system.wall_decay * rim_height(y0, q, system))
    return system.wall_strength * system.quadrature.weight * float(density.sum())


def wall_forces(y0, q, system):
    """(V, F0, FQ, edge share): the wall energy, -dV/dy0, -dV/dQ and the window-end share.

    The exponent -a y(phi) = sum_j b_j cos j phi with b = a (T Q + R e_1 - y0 e_0); the
    density exp(-a y) at the points phi >= 0 (the rim is even in phi) gives the moments
    m_j = sum over all points exp(-a y) cos(j phi), so V = V0 w m_0, F0 = a V and
    FQ_m = -a V0 w (T^T m)_m; edge share = integrand in the two end points over the whole
    sum (rim.EDGE_TOLERANCE bounds it). Five array operations: the loop's cost is theirs.
    """
    quad = system.quadrature
    exponent = system.exponent_coupling.dot(q)
    exponent[1] += system.wall_decay * system.radius
    exponent[0] -= system.wall_decay * y0
    density = quad.mirrored.dot(exponent)
    np.exp(density, out=density)
    moments = density.dot(quad.mirror_weighted)
    total = float(moments[0])
    energy = system.wall_strength * quad.weight * total
    edge = 2.0 * float(density[-1]) / total if total > 0 else 0.0
    return energy, system.wall_decay * energy, system.force_coupling.dot(moments), edge


def internal_energy(q, p, system):
    """Kinetic plus elastic energy of the modes, sum P^2/(2 M_m) + M_m omega^2 Q^2 / 2."""
    return float(0.5 * np.sum(p * p / system.modal_mass)
                 + 0.5 * np.sum(system.modal_mass * system.omega**2 * q * q))


def mode_energies(q, p, system):
    """Energy of each mode (array)."""
    return 0.5 * p * p / system.modal_mass + 0.5 * system.modal_mass * system.omega**2 * q * q


def translational_energy(p0, system):
    return 0.5 * p0 * p0 / system.mass


def hamiltonian(state, system):
    """Total energy H (Y R^2)."""
    return (translational_energy(state.p0, system) + internal_energy(state.q, state.p, system)
            + wall_energy(state.y0, state.q, system))
