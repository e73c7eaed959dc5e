"""Continuum theory of the 2D impact, in reduced units: lengths in R, times in R/c, forces
per unit thickness in Y R. With R = c = Y = 1 the density is rho = Y/c^2 = 1 and the disk
mass per unit thickness is M = rho pi R^2 = pi.

- The 2D Hertz law of the seed (its eq. hertz), h = (F / (pi Y)) [ln(4 pi Y R / (F (1 - sigma^2))) - 1]:
  hertz_compression and hertz_force (F given h, by root finding), those of diskimpact.hertz.
- The 2D quasi-static theory (the seed's eq. 2d-quasi): M h'' = -(pi Y / ln(4R/h)) (h + A h'),
  integrated from first touch to the moment the total force returns to zero.
- The contact time of Gerl & Zippelius, tau = (pi R / c) sqrt(ln(4 c / v)).

In reduced units M h'' = -F becomes eta'' = -f / pi, with eta = h/R, f = F/(Y R), s = t c/R.
"""

from dataclasses import dataclass
import math

import numpy as np

from diskimpact.defaults import POISSON_RATIO
from diskimpact.hertz import gerl_zippelius_compression, hertz_compression, hertz_force  # noqa: F401 (public here too)


def quasistatic_force(compression, rate=0.0, damping=0.0):
    """F/(Y R) of the 2D quasi-static theory: pi (h + A h') / ln(4R/h), reduced (A in R/c)."""
    compression = np.asarray(compression, dtype=float)
    safe = np.where(compression > 0, compression, 1.0)
    force = math.pi * (compression + damping * rate) / np.log(4.0 / safe)
    return np.where(compression > 0, force, 0.0)


@dataclass(frozen=True)
class QuasistaticImpact:
    """One impact of the quasi-static theory; arrays sampled on its own time grid."""

    impact_velocity: float
    damping: float
    cor: float
    contact_time: float       # R/c
    max_compression: float    # R
    time: np.ndarray
    compression: np.ndarray
    force: np.ndarray


def quasistatic_impact(impact_velocity, damping=0.0, samples=2000):
    """Integrate eta'' = -f(eta, eta')/pi from first touch (eta = 0, eta' = v) to zero force.

    impact_velocity in c, damping A c / R (dimensionless). Returns a QuasistaticImpact.
    """
    from scipy.integrate import solve_ivp  # scipy: imported where it is used (seconds for every analysis job)

    if not impact_velocity > 0:
        raise ValueError(f"impact_velocity must be > 0, got {impact_velocity!r}")
    if damping < 0:
        raise ValueError(f"damping must be >= 0, got {damping!r}")

    def rhs(_, state):
        eta, rate = state
        return [rate, -float(quasistatic_force(eta, rate, damping)) / math.pi]

    def released(_, state):  # total force back to zero on the way out
        return state[0] + damping * state[1] if state[1] < 0 else 1.0

    released.terminal, released.direction = True, -1
    tau_guess = math.pi * math.sqrt(math.log(4 / impact_velocity))
    solution = solve_ivp(rhs, (0.0, 10 * tau_guess), [0.0, impact_velocity], events=released,
                         rtol=1e-10, atol=1e-14 * max(impact_velocity, 1e-3), dense_output=True,
                         max_step=tau_guess / 200)
    if not solution.t_events[0].size:
        raise RuntimeError(f"quasi-static impact at v = {impact_velocity} did not end")
    end = solution.t_events[0][0]
    rebound = solution.y_events[0][0][1]
    time = np.linspace(0.0, end, samples)
    eta, rate = solution.sol(time)
    return QuasistaticImpact(impact_velocity, damping, -rebound / impact_velocity, end,
                             float(eta.max()), time, eta, quasistatic_force(eta, rate, damping))


def damping_for_cor(impact_velocity, cor):
    """The quasi-static damping A c/R that gives `cor` at `impact_velocity`."""
    from scipy.optimize import brentq  # scipy: imported where it is used (seconds for every analysis job)

    if not 0 < cor < 1:
        raise ValueError(f"cor must lie in (0, 1), got {cor!r}")
    return brentq(lambda a: quasistatic_impact(impact_velocity, a).cor - cor, 0.0, 50.0, xtol=1e-12)


def gerl_zippelius_contact_time(impact_velocity):
    """tau c / R = pi sqrt(ln(4 c / v))."""
    return math.pi * np.sqrt(np.log(4.0 / np.asarray(impact_velocity, dtype=float)))


def hertz_contact_time(impact_velocity, poisson=POISSON_RATIO):
    """Contact time (R/c) of an elastic impact under the full 2D Hertz law, integrated.

    Uses energy conservation: t = 2 int_0^h* dh / sqrt(v^2 - (2/pi) int_0^h f dh'), with
    the substitution h = h* (1 - u^2) to remove the turning-point singularity.
    """
    from scipy.optimize import brentq  # scipy: imported where it is used (seconds for every analysis job)

    from scipy.integrate import quad

    def potential(eta):  # (2/pi) int_0^eta f, per unit mass term
        return (2 / math.pi) * quad(lambda x: hertz_force(x, poisson), 0.0, eta, limit=200)[0]

    v2 = impact_velocity**2
    turning = brentq(lambda eta: potential(eta) - v2, 1e-14, 0.6, xtol=1e-15)

    def integrand(u):
        eta = turning * (1 - u * u)
        remaining = v2 - potential(eta)
        return 2 * turning * u / math.sqrt(max(remaining, 1e-300))

    return 2 * quad(integrand, 0.0, 1.0, limit=200)[0]
