"""Model L pressed quasi-statically onto the wall: the equilibrium of the linearised network
under a uniform body force (the inertial load of a decelerating disk) balanced by the wall.

Lattice units (m = kappa = d0 = 1). The wall is the impact's, V0 (exp(-a y) - exp(-a)) on
every site below y = 1 d0. Each site carries the downward force F / N, so the wall pushes
back with F in total. The equilibrium minimises

    E(u) = u.K u / 2 + sum_i V(y_i) + (F / N) sum_i y_i,    y_i = rest height + u_iy,

found by Newton's method (the Hessian is K plus the wall's curvature on the y-coordinates).
The horizontal translation and the rotation are the Hessian's null space; the load and the
disk are mirror-symmetric about x = 0, so the solution has u_x = 0 on that axis, and pinning
u_x of two sites on it removes both.

K does not change with the load, only the few sites within the wall's reach do: K plus a
unit spring under each bottom-row site (A, positive definite) is factored once per disk
(diskimpact.network.pressing.ContactSolver, which model A's static law shares), and each
Newton step is an A-solve corrected on the contact coordinates (Woodbury), their columns of
A^-1 kept across steps and loads.
"""

import math

import numpy as np

from ..network.lattice import static_compression
from ..network.pressing import contact_solver
from .dynamics import WALL_CUTOFF

STEP_TOLERANCE = 1e-9   # d0: converged when a Newton step moves no site further (h is 1e-2 to 1 d0)
MAX_ITERATIONS = 50


class StaticSolveError(RuntimeError):
    """The Newton iteration did not converge."""


def _wall_terms(y, decay, strength):
    """(energy, dV/dy, d2V/dy2) of the wall at heights y."""
    near = y < WALL_CUTOFF
    boltzmann = np.where(near, strength * np.exp(-decay * np.minimum(y, WALL_CUTOFF)), 0.0)
    energy = float(np.sum(np.where(near, boltzmann - strength * math.exp(-decay * WALL_CUTOFF), 0.0)))
    return energy, -decay * boltzmann, decay * decay * boltzmann


def press(disk, force, wall_decay, wall_strength, offsets=None):
    """Equilibrium of `disk` (a LatticeDisk) under total load `force` (kappa d0).

    offsets: (N,) d0 added to each site's height where the wall meets it (pressing.circle_offsets:
    a smooth circular rim on the lattice), or None.
    Returns dict(positions (N, 2) with the wall at y = 0, compression h (d0): the rest distance
    from the centre of mass down to the lowest site minus the loaded one (heights as the wall sees
    them), lowest height, wall force, iterations, residual (the largest force imbalance on a site,
    kappa d0: round-off stops it near 1e-11, where h has converged to 1e-9 relative)).
    """
    if not force > 0:
        raise ValueError(f"the load must be > 0, got {force!r}")
    n = disk.n_points
    per_site = force / n
    offsets = np.zeros(n) if offsets is None else np.asarray(offsets, dtype=float)
    seen = disk.positions[:, 1] + offsets          # rest heights as the wall sees them
    lowest = seen.min()
    bottom = int(np.sum(seen < lowest + 1e-9))
    # start: the rigid disk whose bottom row alone carries the load
    start = math.log(wall_decay * wall_strength * bottom / force) / wall_decay
    if not 0 < start < WALL_CUTOFF:
        raise ValueError(f"load {force:g} kappa d0 is outside the wall's range (start height {start:g} d0)")
    rest = disk.positions + np.array([0.0, start - lowest])
    solver = contact_solver(disk)
    stiffness, free = solver.stiffness, solver.free
    u = np.zeros(2 * n)

    def energy_and_gradient(u):
        y = rest[:, 1] + u[1::2]
        wall_energy, slope, curvature = _wall_terms(y + offsets, wall_decay, wall_strength)
        ku = stiffness @ u
        gradient = ku.copy()
        gradient[1::2] += slope + per_site
        energy = 0.5 * float(u @ ku) + wall_energy + per_site * float(np.sum(y))
        return energy, gradient, curvature

    energy, gradient, curvature = energy_and_gradient(u)
    for iteration in range(1, MAX_ITERATIONS + 1):
        step = np.zeros(2 * n)
        step[free] = solver.solve(curvature, -gradient[free])
        scale = 1.0
        while True:  # backtrack: the exponential wall punishes a full step that overshoots
            trial = u + scale * step
            new_energy, new_gradient, new_curvature = energy_and_gradient(trial)
            if new_energy <= energy + 1e-4 * scale * float(gradient @ step) or scale < 1e-12:
                break
            scale *= 0.5
        u, energy, gradient, curvature = trial, new_energy, new_gradient, new_curvature
        residual = float(np.max(np.abs(gradient[free])))
        if scale * float(np.max(np.abs(step))) < STEP_TOLERANCE:
            break
    else:
        raise StaticSolveError(f"model L static solve: residual {residual:.3g} after {MAX_ITERATIONS} iterations")
    positions = rest + u.reshape(n, 2)
    return summarise(disk, positions, wall_decay, wall_strength, offsets) | {
        "iterations": iteration, "residual": residual}


def summarise(disk, positions, wall_decay, wall_strength, offsets=None):
    """The compression h, lowest height and wall force of an equilibrium `positions` (wall at y = 0),
    heights as the wall sees them (offsets: see press)."""
    offsets = np.zeros(disk.n_points) if offsets is None else offsets
    seen = positions[:, 1] + offsets
    _, slope, _ = _wall_terms(seen, wall_decay, wall_strength)
    ycm, ymin = float(positions[:, 1].mean()), float(seen.min())
    if disk.rest_lengths is None:   # the triangular lattice: its centre of mass is its centre (at y = 0)
        compression = -float((disk.positions[:, 1] + offsets).min()) - (ycm - ymin)
    else:
        compression = static_compression(disk, positions, seen)
    return {"positions": positions, "compression": compression,
            "lowest_height": ymin, "wall_force": float(-slope.sum())}
