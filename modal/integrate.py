"""Fourth-order symplectic integration of model B.

Splitting: H = H_free + V, with H_free = p0^2/(2M) + sum (P^2/(2 M_m) + M_m omega^2 Q^2/2)
(free flight and free vibration, advanced exactly: a rotation per mode) and V the wall
energy (a kick). Strang splitting S(tau) = kick(tau/2) free(tau) kick(tau/2) is symmetric and
second order; Yoshida's triple jump S(w1 tau) S(w0 tau) S(w1 tau),
w1 = 1 / (2 - 2^(1/3)), w0 = -2^(1/3) w1, is fourth order (the Forest-Ruth scheme).
Advancing the harmonic part exactly means the high modes (omega dt up to 0.3 for kR = 50)
add no time-step error and no stability limit of their own; all error comes from the wall.
Out of contact V and its derivatives vanish, so the modified Hamiltonian equals H again and
the energy error after an impact is what the contact left behind.

Three wall-force evaluations per step (the last of a step is the first of the next).
"""

from dataclasses import dataclass
import math

import numpy as np

from ..errors import ContactNotOverError, InstabilityError
from .hamiltonian import (State, internal_energy, rim_height, rim_indentation, translational_energy,
                          wall_forces)

_CBRT2 = 2.0 ** (1.0 / 3.0)
YOSHIDA4 = (1.0 / (2.0 - _CBRT2), -_CBRT2 / (2.0 - _CBRT2), 1.0 / (2.0 - _CBRT2))
STRANG = (1.0,)
SCHEMES = {4: YOSHIDA4, 2: STRANG}


def free_flow(state, tau, system):
    """Exact flow of H_free over time tau (pure)."""
    omega_tau = system.omega * tau
    cos, sin = np.cos(omega_tau), np.sin(omega_tau)
    stiffness = system.modal_mass * system.omega
    q = cos * state.q + sin * state.p / stiffness
    p = cos * state.p - sin * stiffness * state.q
    return State(state.y0 + tau * state.p0 / system.mass, state.p0, q, p)


def kick(state, tau, system):
    """Exact flow of the wall energy V over time tau (pure): momenta change, positions do not."""
    _, force_y, force_q, _ = wall_forces(state.y0, state.q, system)
    return State(state.y0, state.p0 + tau * force_y, state.q, state.p + tau * force_q)


def strang_step(state, dt, system):
    """kick(dt/2) free(dt) kick(dt/2): symmetric, symplectic, second order."""
    return kick(free_flow(kick(state, 0.5 * dt, system), dt, system), 0.5 * dt, system)


def composition_step(state, dt, system, weights=YOSHIDA4):
    """Strang steps of lengths w_i dt in turn (YOSHIDA4: fourth order)."""
    for weight in weights:
        state = strang_step(state, weight * dt, system)
    return state


@dataclass
class Trajectory:
    """What `run_impact_dynamics` measured (units of hamiltonian.py).

    series: dict of sampled arrays (time, y0, p0, force, wall_energy, energy, indentation,
    rim_gap), final: the last State, energy0: H at t = 0, steps, and per-step extremes.
    """

    series: dict
    final: State
    energy0: float
    steps: int
    max_force: float
    min_y0: float
    max_edge_share: float
    max_drift: float


class _Rotations:
    """cos, sin/(M omega) and sin M omega per distinct substep length (the free flow's arrays)."""

    def __init__(self, system, taus):
        stiffness = system.modal_mass * system.omega
        self.table = {}
        for tau in set(taus):
            phase = system.omega * tau
            self.table[tau] = (np.cos(phase), np.sin(phase) / stiffness, np.sin(phase) * stiffness)


SERIES = ("time", "y0", "p0", "force", "wall_energy", "energy", "indentation", "rim_gap")


class _Recorder:
    """Samples the series and checks the energy; raises InstabilityError on a blow-up."""

    def __init__(self, system, dt, drift_bound, energy0):
        self.system, self.dt, self.drift_bound, self.energy0 = system, dt, drift_bound, energy0
        self.samples = {name: [] for name in SERIES}
        self.max_drift = 0.0

    def __call__(self, step, y0, p0, q, p, energy_wall, force_y):
        system = self.system
        energy = translational_energy(p0, system) + internal_energy(q, p, system) + energy_wall
        drift = (energy - self.energy0) / self.energy0
        when = f"t = {step * self.dt:.6g} R/c (step {step})"
        if not (math.isfinite(drift) and math.isfinite(y0) and math.isfinite(p0)):
            raise InstabilityError(f"model B: non-finite state at {when}: the run went unstable")
        if abs(drift) > self.drift_bound:
            raise InstabilityError(f"model B: energy drift {drift:.3g} at {when} exceeds the bound "
                                   f"{self.drift_bound:g}: the run went unstable")
        self.max_drift = max(self.max_drift, abs(drift))
        values = (step * self.dt, y0, p0, force_y, energy_wall, drift, rim_indentation(q, system),
                  float(rim_height(y0, q, system).min()))
        for name, value in zip(SERIES, values):
            self.samples[name].append(value)

    def series(self):
        return {name: np.asarray(values, dtype=float) for name, values in self.samples.items()}


def stage_lengths(dt, order):
    """(kick lengths, drift lengths) of one step of the composition scheme of `order`."""
    weights = SCHEMES[order]
    kicks = [0.5 * weights[0]] + [0.5 * (a + b) for a, b in zip(weights, weights[1:])] + [0.5 * weights[-1]]
    return [k * dt for k in kicks], [w * dt for w in weights]


def run_impact_dynamics(system, state, dt, stop_energy, sample_every=10, max_steps=10**7,
                        drift_bound=1e-3, order=4, return_height=None):
    """Integrate from `state` until contact is over; return a Trajectory.

    Contact is over when the centre of mass moves away (p0 > 0), the wall energy is back
    below stop_energy and, if return_height is given, y0 is back up at return_height (a
    thermal rim can leave the wall and touch it again while the disk is still slow). Every `sample_every` steps (and at the end) the series get a sample
    and the energy is checked: a non-finite value or |H - H0| / H0 > drift_bound raises
    InstabilityError; running past max_steps raises ContactNotOverError.
    The same steps as composition_step, done in place with the free rotations precomputed.
    """
    kick_dt, drift_dt = stage_lengths(dt, order)
    rotations = _Rotations(system, drift_dt).table
    inverse_mass = 1.0 / system.mass
    y0, p0 = float(state.y0), float(state.p0)
    q, p = np.array(state.q, dtype=float), np.array(state.p, dtype=float)
    energy_wall, force_y, force_q, edge = wall_forces(y0, q, system)
    energy0 = translational_energy(p0, system) + internal_energy(q, p, system) + energy_wall
    record = _Recorder(system, dt, drift_bound, energy0)
    record(0, y0, p0, q, p, energy_wall, force_y)
    max_force, min_y0, max_edge = force_y, y0, edge
    step = 0
    with np.errstate(over="ignore", invalid="ignore"):  # the recorder reports a blow-up
        while True:
            if step >= max_steps:
                raise ContactNotOverError(f"model B: contact not over after {max_steps} steps "
                                          f"(t = {step * dt:.6g} R/c)")
            for tau, kdt in zip(drift_dt, kick_dt):
                p0 += kdt * force_y
                p += kdt * force_q
                y0 += tau * p0 * inverse_mass
                cos, sin_over, sin_times = rotations[tau]
                q, p = cos * q + sin_over * p, cos * p - sin_times * q
                energy_wall, force_y, force_q, edge = wall_forces(y0, q, system)
            p0 += kick_dt[-1] * force_y
            p += kick_dt[-1] * force_q
            step += 1
            max_force, min_y0, max_edge = max(max_force, force_y), min(min_y0, y0), max(max_edge, edge)
            done = p0 > 0 and energy_wall <= stop_energy and (return_height is None or y0 >= return_height)
            if done or step % sample_every == 0:
                record(step, y0, p0, q, p, energy_wall, force_y)
            if done:
                break
    return Trajectory(record.series(), State(y0, p0, q, p), energy0, step, max_force, min_y0,
                      max_edge, record.max_drift)
