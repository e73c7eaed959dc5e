"""The disk's rim seen by the wall: its height y(phi) and the quadrature of the wall integral.

Rim height
----------
phi is the material angle from the downward vertical, so the undeformed rim point sits at
R (sin phi, -cos phi); e_r = (sin phi, -cos phi), e_phi = (cos phi, sin phi). A displacement
u = u_r e_r + u_phi e_phi moves it to the height

    y(phi) = y0 - (R + u_r(R, phi)) cos phi + u_phi(R, phi) sin phi
           = y0 - R cos phi - sum_m Q_m (C_m cos n phi cos phi - S_m sin n phi sin phi).

The seed writes y = y0 + sum Q (C cos n phi cos phi - S sin n phi sin phi): it drops the
undeformed shape -R cos phi (without it the "disk" would be a flat segment at y0), and its
sign of the mode sum amounts to Q -> -Q, a symmetry of the free Hamiltonian.

Each mode's rim term is a short cosine series,
C cos n phi cos phi - S sin n phi sin phi = (C - S)/2 cos (n-1) phi + (C + S)/2 cos (n+1) phi,
so y = y0 - sum_j c_j cos j phi with c = T Q + R e_1: the matrix T (harmonics x modes) has two
entries per mode. Evaluating c first costs O(modes) and then O(points x harmonics), instead
of O(points x modes) for a dense rim matrix.

Quadrature
----------
The wall integral V0 int_{-pi/2}^{pi/2} exp(-a y(phi)) dphi only picks up the contact zone.
We integrate it with the midpoint rule on a window |phi| <= phi_w: the integrand and all its
derivatives are negligible at the window's ends, so the rule converges like the trapezoid rule
for a periodic analytic function (tests/test_modal_rim.py measures it). phi_w comes from an
estimate of the maximum compression h (`quasistatic_compression`, diskimpact.hertz's, where
the Hertz work equals the kinetic energy) through `window_half_width`: rim points with
R (1 - cos phi) > 2 h + (thermal roughness) + WINDOW_MARGIN / a are far above the wall.
The run checks it: the share of the integral in the two end points must stay below
EDGE_TOLERANCE, else the run is redone on a wider window.
"""

from dataclasses import dataclass
import functools
import math

import numpy as np

from ..hertz import quasistatic_compression

# Quadrature spacing: the undeformed integrand exp(-a R (1 - cos phi)) has width 1/sqrt(a R)
# and the rim carries harmonics up to n_max + 1. Measured (1189 modes, v = 0.01 .. 0.2 c): the
# COR changes by 1e-6 at spacing 0.032 rad, 1e-10 at 0.016 and < 1e-12 at 0.008 (a R = 500);
# the default is a factor ~3.5 finer than where differences appear.
SPACING_PER_WIDTH = 0.1       # spacing in units of 1/sqrt(a R)
SPACING_PER_HARMONIC = 1.0 / 8.0  # spacing in units of pi / (n_max + 2): 16 points a wavelength
WINDOW_MARGIN = 40.0          # a * (rim height above the contact) where the window ends
EDGE_TOLERANCE = 1e-10        # largest share of the wall integral allowed in the end points


@dataclass(frozen=True)
class RimQuadrature:
    """Midpoint rule on |phi| <= half_width: points phi, one weight, cos(j phi) table.

    The rim height is a cosine series, even in phi, and the points lie symmetric about 0, so
    the wall integral only needs the points with phi >= 0: mirrored is their cos(j phi)
    table, mirror_weighted the same rows times how many points each stands for (2; 1 for
    phi = 0 itself, the middle of an odd count).
    """

    half_width: float
    spacing: float
    phi: np.ndarray
    weight: float
    cosines: np.ndarray          # (points, harmonics)
    mirrored: np.ndarray         # (points with phi >= 0, harmonics)
    mirror_weighted: np.ndarray  # (points with phi >= 0, harmonics)

    @property
    def points(self):
        return len(self.phi)


def harmonic_coupling(table):
    """T (harmonics x modes): rim height deformation = -cos(j phi) . (T Q), j = 0 .. n_max+1."""
    n = table.n
    harmonics = int(n.max()) + 2 if len(n) else 2
    coupling = np.zeros((harmonics, len(n)))
    columns = np.arange(len(n))
    np.add.at(coupling, (np.abs(n - 1), columns), 0.5 * (table.rim_radial - table.rim_tangential))
    np.add.at(coupling, (n + 1, columns), 0.5 * (table.rim_radial + table.rim_tangential))
    return coupling


def default_spacing(wall_decay, harmonics, radius=1.0):
    """Quadrature spacing (rad): min(0.1 / sqrt(a R), pi / (8 harmonics))."""
    return min(SPACING_PER_WIDTH / math.sqrt(wall_decay * radius),
               SPACING_PER_HARMONIC * math.pi / harmonics)


def rim_quadrature(half_width, harmonics, spacing):
    """Midpoint points on [-half_width, half_width] with about `spacing` between them."""
    half_width = min(float(half_width), math.pi / 2)
    count = max(2, int(math.ceil(2.0 * half_width / spacing)))
    weight = 2.0 * half_width / count
    phi = -half_width + weight * (np.arange(count) + 0.5)
    cosines = np.cos(np.outer(phi, np.arange(harmonics)))
    middle = count // 2  # phi[middle:] >= 0, phi[middle] = 0 for an odd count
    mirrored = np.ascontiguousarray(cosines[middle:])
    stands_for = np.full(len(mirrored), 2.0)
    stands_for[0] = 1.0 if count % 2 else 2.0
    return RimQuadrature(half_width, weight, phi, weight, cosines, mirrored,
                         np.ascontiguousarray(stands_for[:, None] * mirrored))


@functools.lru_cache(maxsize=256)
def compression_estimate(impact_velocity, mass, sigma):
    """quasistatic_compression(impact_velocity, mass, sigma), the window's estimate (R), kept
    for the process: it costs ~10 ms (a root of the Hertz work over roots of the Hertz law)
    and a sweep's seeds share it."""
    return quasistatic_compression(impact_velocity, mass, sigma)


def window_half_width(compression, roughness, wall_decay, radius=1.0):
    """phi_w where the undeformed rim rises 2 h + 2 roughness + WINDOW_MARGIN / a above contact."""
    rise = 2.0 * compression + 2.0 * roughness + WINDOW_MARGIN / wall_decay
    if rise >= radius:
        return math.pi / 2
    return math.acos(1.0 - rise / radius)
