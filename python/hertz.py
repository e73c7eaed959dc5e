"""The seed's 2D Hertz law of a disk pressed on a flat wall, stated once.

    h = (F / (pi Y)) [ln(4 pi Y R / (F (1 - sigma^2))) - 1]

h: compression (length, R), F: force per unit thickness (Y R), Y: Young's modulus,
R: the disk radius, sigma: Poisson's ratio. The seed writes a leading minus sign, the sign
convention of a force on the disk; here compressive F and h count positive. h(F) rises up to
the force limit F_max = 4 pi Y R e^-2 / (1 - sigma^2) and falls beyond it, so the law is
only meaningful below F_max, that is for h < F_max / (pi Y) (0.61 R at sigma = 1/3).
In the reduced units of model B and of the theory (R = Y = 1) F and h are F/(Y R) and h/R.
"""

import math

import numpy as np

from .defaults import POISSON_RATIO


def _scale(sigma, young, radius):
    """4 pi Y R / (1 - sigma^2) (force per unit thickness): F times the logarithm's argument."""
    return 4.0 * math.pi * young * radius / (1.0 - sigma * sigma)


def _compression(force, scale, young, log):
    """h of the law at force F > 0; log is math.log (floats) or np.log (arrays)."""
    return force / (math.pi * young) * (log(scale / force) - 1.0)


def force_limit(sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """F_max = 4 pi Y R e^-2 / (1 - sigma^2) (force per unit thickness), where h(F) turns over."""
    return _scale(sigma, young, radius) * math.exp(-2.0)


def max_compression(sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """h(F_max) = F_max / (pi Y) (length): the largest compression the law describes."""
    return _compression(force_limit(sigma, young, radius), _scale(sigma, young, radius), young,
                        math.log)


def hertz_compression(force, sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """h (length) of the law at force F > 0 (per unit thickness); float or array like `force`."""
    scale = _scale(sigma, young, radius)
    if np.ndim(force) == 0:
        return _compression(float(force), scale, young, math.log)
    return _compression(np.asarray(force, dtype=float), scale, young, np.log)


def _force_at(compression, sigma, young, radius):
    """F of the law at one compression h (float): the root in (0, F_max], to 1e-14 relative."""
    if compression <= 0:
        return 0.0
    scale = _scale(sigma, young, radius)
    top = scale * math.exp(-2.0)
    limit = _compression(top, scale, young, math.log)
    if compression >= limit:
        raise ValueError(f"compression must stay below {limit:.3f} for the 2D Hertz law "
                         f"(sigma = {sigma:g}, Y = {young:g}, R = {radius:g}), got {compression:g}")

    def excess(force):
        return _compression(force, scale, young, math.log) - compression

    from scipy.optimize import brentq  # imported where it is used: scipy.optimize takes 0.7 s

    return brentq(excess, 1e-300, top, xtol=1e-300, rtol=1e-14)


def hertz_force(compression, sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """F (per unit thickness) of the law at compression h (length); float or array like h.

    Zero where h <= 0. Raises ValueError where h >= max_compression (the law turns over).
    """
    if np.ndim(compression) == 0:
        return _force_at(float(compression), sigma, young, radius)
    values = np.asarray(compression, dtype=float)
    forces = [_force_at(h, sigma, young, radius) for h in values.ravel().tolist()]
    return np.array(forces, dtype=float).reshape(values.shape)


def _hertz_work(compression, sigma, young, radius):
    """int_0^h F dh' (energy per unit thickness) of the law: a 24-point Gauss-Legendre sum."""
    nodes, weights = np.polynomial.legendre.leggauss(24)
    t = 0.5 * compression * (nodes + 1.0)
    return 0.5 * compression * sum(w * hertz_force(x, sigma, young, radius) for x, w in zip(t, weights))


def quasistatic_compression(impact_velocity, mass, sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """h (length) at which the Hertz work int_0^h F dh' equals M v^2 / 2.

    An estimate of the peak compression of an impact at impact_velocity (c) of a disk of
    mass M (per unit thickness); the work is a 24-point Gauss-Legendre sum. Raises
    ValueError if the work up to h = R/2 cannot take up the energy (v above
    quasistatic_velocity_limit: 0.32 c for M = pi, Y = R = 1, sigma = 1/3).
    """
    energy = 0.5 * mass * impact_velocity**2
    upper = 0.5 * radius
    if _hertz_work(upper, sigma, young, radius) < energy:
        raise ValueError(f"impact_velocity {impact_velocity:g} needs a Hertz compression beyond "
                         f"R/2: too fast for the 2D Hertz estimate")
    from scipy.optimize import brentq

    return brentq(lambda h: _hertz_work(h, sigma, young, radius) - energy, 1e-12, upper, rtol=1e-8)


def quasistatic_velocity_limit(mass, sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """The fastest impact (c) quasistatic_compression takes: its Hertz work up to h = R/2 is
    M v^2 / 2."""
    return math.sqrt(2.0 * _hertz_work(0.5 * radius, sigma, young, radius) / mass)


def gerl_zippelius_compression(force, sigma=POISSON_RATIO, young=1.0, radius=1.0):
    """h (length) of Gerl and Zippelius' disk on a wall, h = (F / (pi Y)) [ln(4 pi Y R / F) - 1 - sigma]:
    the same logarithm as the seed's law, another constant (1 + sigma for 1 + ln(1 - sigma^2))."""
    force = np.asarray(force, dtype=float) if np.ndim(force) else float(force)
    log = np.log if np.ndim(force) else math.log
    return force / (math.pi * young) * (log(4.0 * math.pi * young * radius / force) - 1.0 - sigma)
