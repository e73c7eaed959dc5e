"""Model L in normal modes: the linearised network's eigenmodes, advanced exactly, with wall kicks.

The same Hamiltonian as diskimpact.linear.dynamics (velocity Verlet in real space), split as
model B's is: H = p0^2 / 2M + sum (P^2 + omega^2 Q^2) / 2 (the centre of mass and the free
modes, advanced exactly) plus the wall (kicks), in Strang splitting kick(dt/2) free(dt)
kick(dt/2). The modes are the eigenvectors of the stiffness matrix (mass 1 per site); of its
three zero modes only the vertical translation (the centre of mass) is kept: the horizontal
translation and the rotation are never excited by a wall that pushes every site straight up
on a disk that is mirror-symmetric about its vertical axis (lattice_angle 0 or 30, T = 0),
which is what this form is for. The wall acts on the sites of a contact window, those whose
rest height is within `window` of the lowest; a run stops with an error if a site outside it
comes within reach of the wall. Dense: for disks up to R of about 25 (MAX_RADIUS); the
real-space form is the one for big disks. Model L's knob form = modes runs it.
"""

import math

import numpy as np

from ..errors import ContactNotOverError, InstabilityError
from ..network.start_gap import gap_for
from .dynamics import WALL_CUTOFF
from .stiffness import stiffness_matrix

MAX_RADIUS = 25   # d0: 2N = 4.4k, a dense eigendecomposition of a minute


def normal_modes(positions, bonds):
    """(omega (K,), shapes (2N, K)) of the internal modes: the eigenvectors of the stiffness
    matrix with omega^2 > 1e-9, orthonormal (unit mass per site)."""
    squared, vectors = np.linalg.eigh(stiffness_matrix(positions, bonds).toarray())
    keep = squared > 1e-9
    return np.sqrt(squared[keep]), vectors[:, keep]


def run(disk, scene, window=None):
    """Integrate one T = 0 impact of the linearised `disk` in its normal modes; return (result
    dict, series dict, final positions) as diskimpact.linear.dynamics.run does. window: rest
    height above the lowest site (d0) of the sites the wall acts on (None: all)."""
    if scene.temperature > 0:
        raise ValueError("the modal form of model L is for T = 0 (it leaves out the rotation)")
    v, a, v0, dt = scene.impact_velocity, scene.wall_decay, scene.wall_strength, scene.dt
    n = disk.n_points
    gap = gap_for(v, a, v0, scene.gap_tolerance)
    rest = disk.positions + np.array([0.0, gap - disk.positions[:, 1].min()])
    omega, shapes = normal_modes(rest, disk.bonds)
    lowest = rest[:, 1] - rest[:, 1].min()
    near = np.ones(n, dtype=bool) if window is None else lowest <= window
    rest_y, shape_y = rest[near, 1], shapes[1::2][near]        # y-rows of the windowed sites
    rest_out, shape_out = rest[~near, 1], shapes[1::2][~near]  # and of the others, for the guard
    mass = float(n)
    start_height = float(rest[:, 1].mean())                    # the internal modes leave the centre of mass
    cos, sin = np.cos(omega * dt), np.sin(omega * dt)
    y0, p0 = 0.0, -mass * v                                      # shift of every site, momentum
    q, p = np.zeros_like(omega), np.zeros_like(omega)
    threshold = scene.gap_tolerance * 0.5 * v * v

    def wall(y0, q):
        heights = rest_y + y0 + shape_y @ q
        close = heights < WALL_CUTOFF
        push = np.where(close, a * v0 * np.exp(-a * np.minimum(heights, WALL_CUTOFF)), 0.0)
        energy = float(np.sum(push[close])) / a - v0 * math.exp(-a * WALL_CUTOFF) * int(close.sum())
        return energy, float(push.sum()), shape_y.T @ push, float(heights.min())

    energy, force0, force_q, lowest_height = wall(y0, q)
    energy0 = 0.5 * p0 * p0 / mass + energy
    rows, step = [], 0
    while step < scene.max_steps:
        for _ in range(scene.sample_every):
            p0 += 0.5 * dt * force0
            p += 0.5 * dt * force_q
            y0 += dt * p0 / mass
            q, p = cos * q + sin / omega * p, cos * p - omega * sin * q
            energy, force0, force_q, lowest_height = wall(y0, q)
            p0 += 0.5 * dt * force0
            p += 0.5 * dt * force_q
        step += scene.sample_every
        total = 0.5 * p0 * p0 / mass + 0.5 * float(p @ p + (omega * q) @ (omega * q)) + energy
        drift = (total - energy0) / energy0
        rows.append((step * dt, start_height + y0, p0 / mass, lowest_height, force0, energy, drift))
        if not math.isfinite(drift) or abs(drift) > scene.energy_drift_bound:
            raise InstabilityError(f"model L (modes), v = {v} c: energy drift {drift:.3g} at step {step}")
        if lowest_height <= 0:
            raise InstabilityError(f"model L (modes), v = {v} c: a site reached the wall at step {step}")
        if window is not None:
            outside = rest_out + y0 + shape_out @ q
            if outside.size and outside.min() < WALL_CUTOFF:
                raise InstabilityError(f"model L (modes): a site outside the contact window ({window} d0) "
                                       f"reached the wall's range at step {step}; widen the window")
        if p0 > 0 and energy < threshold:
            series = dict(zip(("time", "ycm", "vcm", "ymin", "force", "wall_energy", "drift"),
                              map(np.array, zip(*rows))))
            final = rest + np.array([0.0, y0]) + (shapes @ q).reshape(n, 2)
            result = {"cor": p0 / mass / v, "steps": step, "gap": gap, "drift": drift, "start_height": start_height,
                      "wall_sites": int(near.sum()), "modes": len(omega)}
            return result, series, final
    raise ContactNotOverError(f"model L (modes), v = {v} c: contact not over after {scene.max_steps} steps")
