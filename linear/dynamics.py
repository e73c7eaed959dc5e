"""Model L in real space: velocity Verlet on the linearised network, a sparse matrix a step.

Units are model A's (m = kappa = d0 = k_B = 1, c = 1). The wall is model A's, V0 exp(-a y) on
every site for y < 1 d0 (shifted to zero there, as fix wall/table is), the start and the end
of contact are model A's deck's (diskimpact.network.start_gap): at T = 0 the lowest site starts
at the wall's reach, where its wall energy is eps m v^2 / 2; a thermal disk first runs free for
FREE_RUN_TIME, its centre of mass then starts where the deepest dip of that run would just touch
the reach. The contact is over when the centre of mass moves away, the wall energy is back below
eps m v^2 / 2 and, for a thermal disk, the centre of mass is 3 sqrt(T) d0 above where it stands
with its lowest rest site at the reach (where the old start began); all checked every
sample_every steps.
"""

import math

import numpy as np

from ..errors import ContactNotOverError, InstabilityError
from ..network import disks
from ..network.pressing import circle_offsets
from ..network.start_gap import THERMAL_MARGIN, free_steps, gap_for, wall_reach
from ..trajectory import DumpWriter, box_around
from .stiffness import spring_energy, stiffness_matrix

WALL_CUTOFF = 1.0  # d0, as model A's table


def wall(y, decay, strength):
    """(energy, indices of the sites within reach, their pushes: the y-component of the force)
    of the exponential wall at heights y."""
    near = np.flatnonzero(y < WALL_CUTOFF)
    with np.errstate(over="ignore"):  # a blown-up run: the caller stops it as unstable
        boltzmann = np.exp(-decay * y[near])
    energy = strength * (float(np.sum(boltzmann)) - near.size * math.exp(-decay * WALL_CUTOFF))
    return energy, near, decay * strength * boltzmann


def thermal_velocities(positions, temperature, seed):
    """Maxwellian velocities at the sites, zero momentum and angular momentum, kinetic
    temperature exactly T with 2N - 2 degrees of freedom (model A's `velocity create ... mom yes
    rot yes`; another random stream than LAMMPS', the same distribution)."""
    generator = np.random.default_rng(seed)
    velocities = generator.standard_normal(positions.shape)
    velocities -= velocities.mean(axis=0)
    arm = positions - positions.mean(axis=0)
    inertia = float(np.sum(arm ** 2))
    spin = float(np.sum(arm[:, 0] * velocities[:, 1] - arm[:, 1] * velocities[:, 0])) / inertia
    velocities -= spin * np.column_stack((-arm[:, 1], arm[:, 0]))
    dof = 2 * len(positions) - 2
    velocities *= math.sqrt(temperature * dof / float(np.sum(velocities ** 2)))
    return velocities


def run(disk, scene, trajectory=None):
    """Integrate one impact of the linearised `disk`; return (result dict, series dict, final
    positions). Heights are from the wall (y = 0), as in model A's deck. Raises InstabilityError or ContactNotOverError (no COR then).

    trajectory: a diskimpact.trajectory.TrajectoryRequest: every site is written to its dump at
    step 0, every trajectory.every steps and at the end (result["frames"] counts them)."""
    # lattice units: the scene's v/c and T/T0 times its network's c and m c^2 (network.disks)
    v, temperature = disks.lattice_velocity(scene), disks.lattice_temperature(scene)
    a, v0 = scene.wall_decay, scene.wall_strength
    dt, every = scene.dt, scene.sample_every
    reach = wall_reach(v, a, v0, scene.gap_tolerance)
    free = free_steps(temperature, dt, every)
    if free:
        rest = disk.positions.copy()
        stiffness = stiffness_matrix(rest, disk.bonds)
        x, velocity, excursion = _free_run(rest, stiffness, thermal_velocities(rest, temperature, scene.seed),
                                           dt, every, free)
        depth = float(rest[:, 1].mean() - rest[:, 1].min())
        shift = np.array([0.0, reach + depth + excursion - float(x[:, 1].mean())])
        rest += shift
        x += shift
        gap = float(x[:, 1].min())
    else:
        excursion, depth = 0.0, 0.0
        gap = gap_for(v, a, v0, scene.gap_tolerance, temperature)
        rest = disk.positions + np.array([0.0, gap - disk.positions[:, 1].min()])
        stiffness = stiffness_matrix(rest, disk.bonds)
        x = rest.copy()
        velocity = np.zeros_like(x)
        if temperature > 0:
            velocity += thermal_velocities(rest, temperature, scene.seed)
    velocity[:, 1] -= v
    tangential = disks.lattice_tangential_velocity(scene)
    if tangential:
        velocity[:, 0] += tangential   # an oblique impact: the disk moves along the wall (+x) as well
    n = len(x)
    # the sites the wall acts on: all (model A's wall) or the rim, those with fewer than 6 bonds
    walled = None if scene.wall_sites == "all" else np.flatnonzero(disk.coordination() < 6)
    # rim_gap circle: the wall meets each surface site at the circle's height at its x (pressing.circle_offsets)
    offsets = circle_offsets(disk) if scene.rim_gap == "circle" else None
    if offsets is not None and walled is not None:
        offsets = offsets[walled]
    threshold = scene.gap_tolerance * 0.5 * v * v
    start_height = float(x[:, 1].mean())
    # a thermal disk's contact is over once its centre is back where the old start put it
    clear = start_height if not free else reach + depth + THERMAL_MARGIN * math.sqrt(temperature)

    def forces(positions):
        spring = -(stiffness @ (positions - rest).ravel()).reshape(n, 2)
        heights = positions[:, 1] if walled is None else positions[walled, 1]
        if offsets is not None:
            heights = heights + offsets
        energy, near, push = wall(heights, a, v0)
        spring[near if walled is None else walled[near], 1] += push
        return spring, energy, float(push.sum())

    def total_energy(positions, velocities, wall_energy):
        return 0.5 * float(np.sum(velocities ** 2)) + spring_energy(stiffness, positions - rest) + wall_energy

    force, wall_energy, wall_force = forces(x)
    energy0 = total_energy(x, velocity, wall_energy)
    dump = None if trajectory is None else _Frames(trajectory, x, velocity, disk.radius, walled, a, v0)
    rows = []
    over = False
    step = 0
    while step < scene.max_steps:
        for _ in range(every):
            velocity += 0.5 * dt * force
            x += dt * velocity
            force, wall_energy, wall_force = forces(x)
            velocity += 0.5 * dt * force
        step += every
        if dump is not None and step % trajectory.every == 0:
            dump.write(step, x, velocity)
        ycm, vcm, ymin = float(x[:, 1].mean()), float(velocity[:, 1].mean()), float(x[:, 1].min())
        if offsets is not None:   # the lowest height the wall sees
            ymin = float(np.min((x[:, 1] if walled is None else x[walled, 1]) + offsets))
        drift = (total_energy(x, velocity, wall_energy) - energy0) / energy0
        rows.append((step * dt, ycm, vcm, ymin, wall_force, wall_energy, drift))
        if not (math.isfinite(drift) and math.isfinite(ycm)):
            raise InstabilityError(f"model L, v = {v} c: non-finite state at step {step}")
        if abs(drift) > scene.energy_drift_bound:
            raise InstabilityError(f"model L, v = {v} c: energy drift {drift:.3g} exceeds "
                                   f"{scene.energy_drift_bound:g} at step {step}: the run went unstable")
        if ymin <= 0:
            raise InstabilityError(f"model L, v = {v} c: a site reached the wall at step {step}")
        if vcm > 0 and wall_energy < threshold and (scene.temperature <= 0 or ycm >= clear):
            over = True
            break
    if dump is not None:
        dump.write(step, x, velocity)
        dump.close()
    if not over:
        raise ContactNotOverError(f"model L, v = {v} c: contact not over after {scene.max_steps} steps")
    series = dict(zip(("time", "ycm", "vcm", "ymin", "force", "wall_energy", "drift"), map(np.array, zip(*rows))))
    if tangential:
        result_oblique = {"vx_after": float(velocity[:, 0].mean()), "omega_after": spin(x, velocity)}
    else:
        result_oblique = {}
    result = result_oblique | {"cor": vcm / v, "steps": step, "gap": gap, "drift": drift, "reach": reach, "excursion": excursion,
              "free_steps": free,
              "start_height": start_height, "wall_sites": n if walled is None else len(walled),
              "frames": 0 if dump is None else dump.writer.frames}
    return result, series, x


def spin(positions, velocities):
    """The angular velocity (counter-clockwise, lattice units) of points of unit mass about their
    centre of mass: L_z / I_z."""
    r = positions - positions.mean(axis=0)
    u = velocities - velocities.mean(axis=0)
    return float(np.sum(r[:, 0] * u[:, 1] - r[:, 1] * u[:, 0]) / np.sum(r * r))


def _free_run(rest, stiffness, velocity, dt, every, steps):
    """(positions, velocities, excursion) of the disk after `steps` of free Verlet from its rest
    sites with `velocity`: no wall, no flight. The excursion (d0) is the deepest dip of the lowest
    site below its rest depth under the centre of mass, sampled every `every` steps from the start."""
    x, velocity, n = rest.copy(), velocity.copy(), len(rest)

    def springs(positions):
        return -(stiffness @ (positions - rest).ravel()).reshape(n, 2)

    def depth(positions):
        return float(positions[:, 1].mean() - positions[:, 1].min())

    force = springs(x)
    rest_depth = deepest = depth(x)
    for step in range(1, steps + 1):
        velocity += 0.5 * dt * force
        x += dt * velocity
        force = springs(x)
        velocity += 0.5 * dt * force
        if step % every == 0:
            deepest = max(deepest, depth(x))
    return x, velocity, deepest - rest_depth


class _Frames:
    """The dump of a run (diskimpact.trajectory.DumpWriter), with each site's push from the wall."""

    def __init__(self, request, x, velocity, radius, walled, decay, strength):
        self.writer = DumpWriter(request.path, box_around(x, radius))
        self.walled, self.decay, self.strength = walled, decay, strength
        self.write(0, x, velocity)

    def write(self, step, x, velocity):
        push = np.zeros(len(x))
        sites = np.arange(len(x)) if self.walled is None else self.walled
        _, near, force = wall(x[sites, 1], self.decay, self.strength)
        push[sites[near]] = force
        self.writer.write(step, x, velocity, push)

    def close(self):
        self.writer.close()
