"""Which network a spring-network scene's disk is, and the elastic constants its units come from.

Two networks (the knob `lattice`): the paper's triangular lattice (diskimpact.network.lattice)
and the random isotropic network (diskimpact.network.random_network, seeded by `network_seed`).
Both run in lattice units, m = kappa = d0 = 1 (d0: the triangular lattice's spacing at the same
number density). A scene's velocity and temperature are in its own network's units, c and
T0 = m c^2 / k_B, and its records report times in R / c and forces in Y R with that network's
own Y and c: for the triangular lattice c = 1 in lattice units, for the random network c = 0.991,
so a random disk at 0.1 c moves at 0.0991 d0 sqrt(kappa / m).

The random network's constants are measured (benchmarks/random_network.py, 5 seeds of a periodic
sample 160 d0 wide, results/bench/random_network.json; tests/test_network_disks.py measures them
again on smaller samples): Y = 1.1099 +- 0.0010, sigma = 0.2886 +- 0.0006, density
1.1306 +- 0.0027 m / d0^2, so c = sqrt(Y / rho) = 0.9908.
"""

from dataclasses import dataclass
import functools
import math

from .. import units
from .lattice import build_disk
from .random_network import build_random_disk

LATTICES = ("triangular", "random")


@dataclass(frozen=True)
class ElasticConstants:
    """A network's 2D (plane stress) Young's modulus (kappa), Poisson ratio, number density
    (d0^-2, m = 1) and sound speed c = sqrt(Y / rho) (d0 sqrt(kappa / m)), in lattice units."""

    young: float
    poisson: float
    density: float

    @property
    def sound_speed(self):
        return math.sqrt(self.young / self.density)

    @property
    def longitudinal_speed(self):
        """c_l = c / sqrt(1 - sigma^2) in plane stress (sqrt(9/8) for the triangular lattice)."""
        return self.sound_speed / math.sqrt(1.0 - self.poisson**2)


TRIANGULAR = ElasticConstants(units.LATTICE_YOUNG, units.LATTICE_POISSON, units.LATTICE_DENSITY)
RANDOM = ElasticConstants(young=1.1099, poisson=0.2886, density=1.1306)
CONSTANTS = {"triangular": TRIANGULAR, "random": RANDOM}


def lattice_of(params):
    """The network a scene's params (or settings) name: `lattice`, triangular when absent (older records)."""
    return params.get("lattice", "triangular")


def constants(params):
    """The ElasticConstants of the network `params` name."""
    return CONSTANTS[lattice_of(params)]


def disk(params):
    """The LatticeDisk of `params` (radius, lattice_angle, lattice, network_seed): built once per
    process and disk (the random network takes 0.5 s at R = 20, 5 s at R = 80)."""
    if lattice_of(params) == "random":
        return _random_disk(int(params["radius"]), int(params["network_seed"]))
    return _triangular_disk(int(params["radius"]), float(params.get("lattice_angle", 0.0)))


@functools.lru_cache(maxsize=8)
def _triangular_disk(radius, angle):
    return build_disk(radius, angle)


@functools.lru_cache(maxsize=8)
def _random_disk(radius, network_seed):
    return build_random_disk(radius, network_seed)


def lattice_velocity(scene):
    """The scene's normal speed |v| cos(psi) in lattice units, d0 sqrt(kappa / m): v/c times its network's c."""
    return scene.normal_velocity * constants(scene.to_dict()).sound_speed


def lattice_tangential_velocity(scene):
    """The scene's speed along the wall |v| sin(psi) in lattice units (0 head-on)."""
    return scene.tangential_velocity * constants(scene.to_dict()).sound_speed


def lattice_temperature(scene):
    """The scene's temperature in lattice units (k_B = m = kappa = d0 = 1): T/T0 times m c^2."""
    return scene.temperature * constants(scene.to_dict()).sound_speed ** 2
