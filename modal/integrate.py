"""Integration of model B (fourth-order symplectic by default), as small pure steps and a driver.

Splitting: H = H_free + V, with H_free = p0^2/(2M) + sum (P^2/(2 M_m) + M_m omega^2 Q^2/2)
(free flight and free vibration, advanced exactly: a rotation per mode) and V the wall
energy (a kick). Strang splitting S(tau) = kick(tau/2) free(tau) kick(tau/2) is symmetric and
second order; Yoshida's triple jump S(w1 tau) S(w0 tau) S(w1 tau),
w1 = 1 / (2 - 2^(1/3)), w0 = -2^(1/3) w1, is fourth order (the Forest-Ruth scheme).
Advancing the harmonic part exactly means the high modes (omega dt up to 0.3 for kR = 50)
add no time-step error and no stability limit of their own; all error comes from the wall.
Out of contact V and its derivatives vanish, so the modified Hamiltonian equals H again and
the energy error after an impact is what the contact left behind.

The pieces: free_flow and kick (the two exact flows), strang_step and composition_step (the
reference composition), make_step (the same kick and free_flow with adjacent kicks merged and
the rotations precomputed: three wall-force evaluations a step, the last of a step being the
first of the next), make_rk4_step (the non-symplectic baseline: classical Runge-Kutta on
the whole H, equations_of_motion, harmonic forces included, so omega_max dt <= 2 sqrt(2);
four wall-force evaluations a step), STEPPERS (model B's integrator knob: "yoshida4", the
default, "strang" and "rk4"; make_integrator_step looks one up), run_until (the driver), its
stop rule contact_over and its observers: callables observer(index, state, wall, last), here
the observe methods of Every, Sampler, EnergyGuard, Extremes and StepBudget (a bound method
is cheaper to call than __call__). Only the steppers' wall_forces argument knows how the rim
meets the wall: any system with omega, modal_mass and mass and any wall_forces(y0, q, system)
-> (V, -dV/dy0, -dV/dQ, edge share) runs through the same loop. run_impact_dynamics composes
them for model B.
"""

from dataclasses import dataclass
import functools
import math
from typing import NamedTuple

import numpy as np

from ..errors import ContactNotOverError, InstabilityError
from .hamiltonian import (State, internal_energy, rim_height, rim_indentation, translational_energy,
                          wall_forces)

_CBRT2 = 2.0 ** (1.0 / 3.0)
YOSHIDA4 = (1.0 / (2.0 - _CBRT2), -_CBRT2 / (2.0 - _CBRT2), 1.0 / (2.0 - _CBRT2))
STRANG = (1.0,)
SCHEMES = {"yoshida4": YOSHIDA4, "strang": STRANG}  # integrator name -> composition weights
RK4_STABILITY = 2.0 * math.sqrt(2.0)  # largest omega dt at which RK4 keeps an oscillator bounded
SERIES = ("time", "y0", "p0", "force", "wall_energy", "energy", "indentation", "rim_gap")
# State((y0, p0, q, p)) without the NamedTuple's Python-level __new__: a third cheaper, and the
# loop makes seven a step
_new_state = functools.partial(tuple.__new__, State)


class FreeRotation(NamedTuple):
    """The free flow's arrays for one time tau: cos(omega tau), sin/(M_m omega), sin M_m omega."""

    cos: np.ndarray
    sin_over_stiffness: np.ndarray
    sin_times_stiffness: np.ndarray


def free_rotation(system, tau):
    """The FreeRotation of every mode over time tau (R/c)."""
    stiffness = system.modal_mass * system.omega
    phase = system.omega * tau
    sin = np.sin(phase)
    return FreeRotation(np.cos(phase), sin / stiffness, sin * stiffness)


def free_flow(state, tau, system, rotation=None):
    """Exact flow of H_free over time tau (pure); rotation: free_rotation(system, tau), if known."""
    if rotation is None:
        rotation = free_rotation(system, tau)
    cos, sin_over_stiffness, sin_times_stiffness = rotation
    q = cos * state.q  # new arrays, updated in place: one allocation fewer each (the loop's cost)
    q += sin_over_stiffness * state.p
    p = cos * state.p
    p -= sin_times_stiffness * state.q
    return _new_state((state.y0 + tau * state.p0 * (1.0 / system.mass), state.p0, q, p))


def kick(state, tau, wall):
    """Exact flow of the wall energy V over time tau (pure): momenta change, positions do not.

    wall: wall_forces(y0, q, system) at `state`, (V, -dV/dy0, -dV/dQ, edge share).
    """
    _, force_y, force_q, _ = wall
    p = tau * force_q  # a new array, updated in place
    p += state.p
    return _new_state((state.y0, state.p0 + tau * force_y, state.q, p))


def wall_at(state, system, wall_forces=wall_forces):
    """wall_forces(y0, q, system) at `state`: (V, -dV/dy0, -dV/dQ, edge share)."""
    return wall_forces(state.y0, state.q, system)


def strang_step(state, dt, system, wall_forces=wall_forces):
    """kick(dt/2) free(dt) kick(dt/2): symmetric, symplectic, second order."""
    state = kick(state, 0.5 * dt, wall_at(state, system, wall_forces))
    state = free_flow(state, dt, system)
    return kick(state, 0.5 * dt, wall_at(state, system, wall_forces))


def composition_step(state, dt, system, weights=YOSHIDA4, wall_forces=wall_forces):
    """Strang steps of lengths w_i dt in turn (YOSHIDA4: fourth order)."""
    for weight in weights:
        state = strang_step(state, weight * dt, system, wall_forces)
    return state


def stage_lengths(dt, weights):
    """(kick lengths, drift lengths) of one step of the composition of Strang steps `weights`."""
    kicks = [0.5 * weights[0]] + [0.5 * (a + b) for a, b in zip(weights, weights[1:])] + [0.5 * weights[-1]]
    return [k * dt for k in kicks], [w * dt for w in weights]


def make_step(system, dt, weights=YOSHIDA4, wall_forces=wall_forces):
    """composition_step of `weights` over dt as step(state, wall) -> (state after dt, its wall).

    wall is wall_forces at `state`; passing it on saves one wall-force evaluation a step.
    The same kick and free_flow as composition_step, with adjacent half kicks merged and the
    free rotations computed once: a step agrees with composition_step to round-off. The
    loop does their arithmetic, operation for operation, on plain local arrays and builds
    one State at the end (the calls and States in between cost a fifth of a step).
    """
    kick_lengths, drift_lengths = stage_lengths(dt, weights)
    rotations = [free_rotation(system, tau) for tau in drift_lengths]
    stages = list(zip(kick_lengths, drift_lengths, rotations))
    last_kick, inverse_mass = kick_lengths[-1], 1.0 / system.mass

    def step(state, wall):
        y0, p0, q, p = state
        for kick_length, drift_length, (cos, sin_over_stiffness, sin_times_stiffness) in stages:
            kicked = kick_length * wall[2]  # kick
            kicked += p
            p0 = p0 + kick_length * wall[1]
            q_new = cos * q  # free_flow
            q_new += sin_over_stiffness * kicked
            p = cos * kicked
            p -= sin_times_stiffness * q
            q, y0 = q_new, y0 + drift_length * p0 * inverse_mass
            wall = wall_forces(y0, q, system)
        p_new = last_kick * wall[2]
        p_new += p
        return _new_state((y0, p0 + last_kick * wall[1], q, p_new)), wall

    return step


def equations_of_motion(state, wall, system):
    """dstate/dt of the whole Hamiltonian H at `state` as a State (pure); wall: wall_forces there.

    dy0/dt = p0 / M, dp0/dt = -dV/dy0, dQ/dt = P / M_m, dP/dt = -M_m omega^2 Q - dV/dQ.
    """
    _, force_y, force_q, _ = wall
    force = system.modal_mass * system.omega**2 * state.q  # a new array, updated in place
    np.subtract(force_q, force, out=force)
    return _new_state((state.p0 / system.mass, force_y, state.p / system.modal_mass, force))


def _advance(state, tau, rate):
    """state + tau * rate, component by component (a new State)."""
    return _new_state((state.y0 + tau * rate.y0, state.p0 + tau * rate.p0,
                       state.q + tau * rate.q, state.p + tau * rate.p))


def make_rk4_step(system, dt, wall_forces=wall_forces):
    """Classical 4th-order Runge-Kutta on the whole H (modes and wall alike) as
    step(state, wall) -> (state after dt, its wall), the signature of make_step.

    The non-symplectic baseline: no exact free flow, so the harmonic modes bound the step,
    omega_max dt <= 2 sqrt(2) (the imaginary-axis reach of RK4's stability region); a dt past
    that raises InstabilityError here, one that is only past the wall's limit is caught by
    the run's EnergyGuard. Four wall-force evaluations a step: three stages and the end.
    """
    omega_max = float(np.max(system.omega)) if len(system.omega) else 0.0
    if not omega_max * dt <= RK4_STABILITY:
        raise InstabilityError(f"rk4: dt = {dt:g} R/c is past the stability limit of the fastest "
                               f"mode, omega_max dt = {omega_max * dt:.4g} > 2 sqrt(2) "
                               f"(omega_max = {omega_max:.4g} c/R): the run would go unstable")
    half, sixth = 0.5 * dt, dt / 6.0

    def step(state, wall):
        k1 = equations_of_motion(state, wall, system)
        middle = _advance(state, half, k1)
        k2 = equations_of_motion(middle, wall_forces(middle.y0, middle.q, system), system)
        middle = _advance(state, half, k2)
        k3 = equations_of_motion(middle, wall_forces(middle.y0, middle.q, system), system)
        end = _advance(state, dt, k3)
        k4 = equations_of_motion(end, wall_forces(end.y0, end.q, system), system)
        state = _new_state(tuple(x + sixth * (a + 2.0 * (b + c) + d)
                                 for x, a, b, c, d in zip(state, k1, k2, k3, k4)))
        return state, wall_forces(state.y0, state.q, system)

    return step


# integrator name (model B's knob) -> make(system, dt, wall_forces=...) -> step(state, wall)
STEPPERS = {**{name: functools.partial(make_step, weights=weights) for name, weights in SCHEMES.items()},
            "rk4": make_rk4_step}


def make_integrator_step(integrator, system, dt, wall_forces=wall_forces):
    """The step of the integrator called `integrator` (a key of STEPPERS) over dt."""
    try:
        make = STEPPERS[integrator]
    except KeyError:
        raise ValueError(f"integrator must be one of {', '.join(STEPPERS)}, got {integrator!r}") from None
    return make(system, dt, wall_forces=wall_forces)


def run_until(state, wall, step, until, observers=()):
    """Apply `step` to (state, wall) until until(index, state, wall) is true; return
    (steps taken, final state, its wall).

    until is asked after every step. Each of the callables observer(index, state, wall, last)
    sees the start (index 0, last False) and every step after it; last is True for the one
    that ended the run. Observers record, or raise to stop a run that has gone wrong.
    """
    for observe in observers:
        observe(0, state, wall, False)
    index = 0
    while True:
        state, wall = step(state, wall)
        index += 1
        last = until(index, state, wall)
        for observe in observers:
            observe(index, state, wall, last)
        if last:
            return index, state, wall


def contact_over(stop_energy, return_height=None):
    """Stop rule for run_until: the centre of mass moves away (p0 > 0), the wall energy is
    below stop_energy and, if return_height is given, y0 is back up at return_height."""

    def over(index, state, wall):
        return (state.p0 > 0 and wall[0] <= stop_energy
                and (return_height is None or state.y0 >= return_height))

    return over


def total_energy(state, wall, system):
    """H = p0^2/(2M) + internal energy of the modes + V (Y R^2); wall: wall_forces at `state`."""
    return (translational_energy(state.p0, system) + internal_energy(state.q, state.p, system)
            + wall[0])


class Every:
    """Observer: passes index 0, every `interval`-th step and the last on to `observers`."""

    def __init__(self, interval, observers):
        self.interval, self.observers = interval, tuple(observers)

    def observe(self, index, state, wall, last):
        if last or index % self.interval == 0:
            for observe in self.observers:
                observe(index, state, wall, last)


class Sampler:
    """Observer: appends measure(index, state, wall), the values of `names`, at each point it
    sees; `series()` gives them as a dict of float arrays."""

    def __init__(self, names, measure):
        self.names, self.measure = tuple(names), measure
        self.samples = {name: [] for name in self.names}

    def observe(self, index, state, wall, last):
        for name, value in zip(self.names, self.measure(index, state, wall)):
            self.samples[name].append(value)

    def series(self):
        return {name: np.asarray(values, dtype=float) for name, values in self.samples.items()}


class EnergyGuard:
    """Observer: raises InstabilityError at a point it sees where the state is not finite or
    |H - H0| / H0 exceeds `bound` (wrap it in Every to check only some steps).

    drift: (H - H0) / H0 at the last point checked; max_drift: the largest |drift|.
    dt (R/c) only dates the message; label names the model in it.
    """

    def __init__(self, system, energy0, bound, dt, label="model B"):
        self.system, self.energy0, self.bound = system, energy0, bound
        self.dt, self.label = dt, label
        self.drift = self.max_drift = 0.0

    def observe(self, index, state, wall, last):
        self.drift = drift = (total_energy(state, wall, self.system) - self.energy0) / self.energy0
        if not (math.isfinite(drift) and math.isfinite(state.y0) and math.isfinite(state.p0)):
            raise InstabilityError(f"{self.label}: non-finite state at {self._when(index)}: "
                                   f"the run went unstable")
        if abs(drift) > self.bound:
            raise InstabilityError(f"{self.label}: energy drift {drift:.3g} at {self._when(index)} "
                                   f"exceeds the bound {self.bound:g}: the run went unstable")
        self.max_drift = max(self.max_drift, abs(drift))

    def _when(self, index):
        return f"t = {index * self.dt:.6g} R/c (step {index})"


class Extremes:
    """Observer: the largest wall force F0, lowest y0 and largest edge share over all steps."""

    def __init__(self):
        self.max_force, self.min_y0, self.max_edge_share = -math.inf, math.inf, -math.inf

    def observe(self, index, state, wall, last):
        _, force_y, _, edge_share = wall
        if force_y > self.max_force:  # the comparisons max() makes, at a third of its cost
            self.max_force = force_y
        if state.y0 < self.min_y0:
            self.min_y0 = state.y0
        if edge_share > self.max_edge_share:
            self.max_edge_share = edge_share


class StepBudget:
    """Observer: raises ContactNotOverError once max_steps steps have not ended the run."""

    def __init__(self, max_steps, dt, label="model B"):
        self.max_steps, self.dt, self.label = max_steps, dt, label

    def observe(self, index, state, wall, last):
        if index >= self.max_steps and not last:
            raise ContactNotOverError(f"{self.label}: contact not over after {self.max_steps} "
                                      f"steps (t = {index * self.dt:.6g} R/c)")


def impact_measure(system, dt, guard):
    """Sampler measure of model B's SERIES: time (R/c), y0, p0, F0, V, (H - H0)/H0,
    indentation -u_r(R, 0) and lowest rim height (units of hamiltonian.py).

    The drift is the one `guard` (an EnergyGuard that sees each point just before the
    sampler) checked at the same point: H is computed once a sample.
    """

    def measure(index, state, wall):
        energy, force_y, _, _ = wall
        lowest = float(rim_height(state.y0, state.q, system).min())
        return (index * dt, state.y0, state.p0, force_y, energy, guard.drift,
                rim_indentation(state.q, system), lowest)

    return measure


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


def run_impact_dynamics(system, state, dt, stop_energy, sample_every=10, max_steps=10**7,
                        drift_bound=1e-3, integrator="yoshida4", return_height=None, observers=()):
    """Integrate from `state` until contact is over; return a Trajectory.

    Contact is over when the centre of mass moves away (p0 > 0), the wall energy is back
    below stop_energy and, if return_height is given, y0 is back up at return_height (a
    thermal rim can leave the wall and touch it again while the disk is still slow). Every
    `sample_every` steps (and at the end) the series get a sample and the energy is checked:
    a non-finite value or |H - H0| / H0 > drift_bound raises InstabilityError; running past
    max_steps raises ContactNotOverError. The steps are those of `integrator` (a key of
    STEPPERS), driven by run_until. observers: more observers, each seeing every step after
    the run's own (a trajectory's frames, sites.SiteFrames); none by default.
    """
    state = State(float(state.y0), float(state.p0), np.asarray(state.q, dtype=float),
                  np.asarray(state.p, dtype=float))
    wall = wall_at(state, system, wall_forces)
    energy0 = total_energy(state, wall, system)
    guard = EnergyGuard(system, energy0, drift_bound, dt)
    sampler = Sampler(SERIES, impact_measure(system, dt, guard))
    extremes = Extremes()
    sampled = Every(sample_every, (guard.observe, sampler.observe))
    observers = (sampled.observe, extremes.observe, StepBudget(max_steps, dt).observe, *observers)
    step = make_integrator_step(integrator, system, dt, wall_forces)
    with np.errstate(over="ignore", invalid="ignore"):  # the guard reports a blow-up
        steps, final, _ = run_until(state, wall, step, contact_over(stop_energy, return_height),
                                    observers)
    return Trajectory(sampler.series(), final, energy0, steps, extremes.max_force, extremes.min_y0,
                      extremes.max_edge_share, guard.max_drift)
