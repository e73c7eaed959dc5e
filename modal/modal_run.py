"""Model B's run: the widening contact window, the integration and the ImpactResult."""

import contextlib
import math
import sys

import numpy as np

from .. import contact
from ..oblique import oblique_results, oblique_units
from ..record import Configuration, ImpactResult
from . import hamiltonian, integrate, mode_tables, modes, rim, sites, thermal
from .schemes import INTEGRATORS

WINDOW_GROWTH = 2.0  # a window found too narrow is redone this much wider (at most pi/2)
RIM_POINTS = 360     # points of the rim in the configuration a record keeps


def run_modal_impact(scene, verbose=False, table=None, dump=None):
    """Run one model B impact of `scene`; return its ImpactResult (see ModalModel.run).

    dump: a diskimpact.trajectory.TrajectoryRequest: the sites of sites.polar_grid written at
    step 0, every dump.every steps and the last, and the ImpactResult's trajectory says what
    they are; None: no trajectory (the run is the same either way). A given table must have the
    scene's Poisson ratio (ValueError otherwise): the record says the scene's.

    An oblique scene runs as the head-on impact at its normal speed |v| cos(psi): the flat wall is
    frictionless and pushes each rim point along y by its height alone, which the motion along
    the wall does not change, so the centre keeps v_t exactly; and the modes are the symmetric
    ones, with no rotation among them, so the disk leaves without spin (oblique.py's measures)."""
    oblique = scene
    if scene.angle:
        scene = scene.with_(impact_velocity=scene.normal_velocity, angle=0.0)
    selection = "given table" if table is not None else (
        "paper box" if mode_tables.paper_truncation(scene.modes) else "lowest frequencies")
    if table is None:
        table = mode_tables.select_modes(scene.modes, scene.poisson_ratio)
    elif table.sigma != scene.poisson_ratio:
        raise ValueError(f"the given mode table has sigma = {table.sigma!r}, the scene poisson_ratio = "
                         f"{scene.poisson_ratio!r}")
    if verbose:
        print(f"model B: {len(table)} modes ({selection}), {scene.integrator}, dt = {scene.dt:g} R/c, "
              f"v = {scene.impact_velocity:g} c, T = {scene.temperature:g} T0: integrating", file=sys.stderr)
    mass = hamiltonian.disk_mass()
    stop_energy = scene.gap_tolerance * 0.5 * mass * scene.impact_velocity**2
    probe = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength, 0.1)
    q0, p0 = thermal.thermal_modes(scene.temperature, probe, scene.seed)
    estimate = rim.compression_estimate(scene.impact_velocity, mass, table.sigma)
    roughness = _thermal_roughness(q0, p0, probe, table)
    half_width = rim.window_half_width(estimate, roughness, scene.wall_decay)
    margin = roughness if scene.temperature > 0 else 0.0
    grid = None if dump is None else sites.polar_grid(table)
    system, trajectory, start_height, restarts, frames = _run_widening_window(
        scene, table, q0, p0, stop_energy, half_width, scene.quadrature_spacing,
        scene.integrator, margin, dump, grid)
    if verbose:
        print(f"model B: contact over after {trajectory.steps} steps (t = {trajectory.steps * scene.dt:.4g} R/c), "
              f"COR {trajectory.final.p0 / (mass * scene.impact_velocity):.6f}, window widened {restarts} times",
              file=sys.stderr)
    result = _impact_result(scene, table, selection, system, trajectory, start_height, estimate,
                            restarts, q0)
    result.results |= oblique_results(oblique, result.cor, oblique.tangential_velocity, 0.0)
    result.units |= oblique_units(oblique)
    if dump is not None:
        result.trajectory = sites.trajectory_sites(grid, frames, dump.every)
    return result


def _run_widening_window(scene, table, q0, p0, stop_energy, half_width, spacing, integrator, margin,
                         dump=None, grid=None):
    """Integrate the impact; redo it on a wider window while the window's ends carry more
    than rim.EDGE_TOLERANCE of the wall integral (at pi/2 the window is the whole lower rim,
    the model's own integral). Returns (system, trajectory, start height, restarts, frames).

    dump (a TrajectoryRequest) and grid (a sites.PolarGrid): each run writes the grid's
    frames to dump.path afresh, so the file holds the accepted run's only; frames counts them
    (0 without a dump).

    margin (R) raises the start above the height where the wall energy is negligible, so that
    thermal rim motion cannot reach the wall early; with a margin the contact is only over
    once the disk is back at its start height."""
    restarts = 0
    while True:
        system = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength, half_width,
                                          spacing)
        start_height = _start_height(system, q0, stop_energy) + margin
        state = hamiltonian.State(start_height, -system.mass * scene.impact_velocity, q0, p0)
        frames = None if dump is None else sites.SiteFrames(dump.path, grid, system, state)
        observers = () if frames is None else (integrate.Every(dump.every, (frames.observe,)).observe,)
        try:
            with _one_blas_thread():
                trajectory = integrate.run_impact_dynamics(
                    system, state, scene.dt, stop_energy, sample_every=scene.sample_every,
                    max_steps=scene.max_steps, drift_bound=scene.energy_drift_bound,
                    integrator=integrator, return_height=start_height if margin > 0 else None,
                    observers=observers)
        finally:
            if frames is not None:
                frames.close()
        if (trajectory.max_edge_share <= rim.EDGE_TOLERANCE
                or system.quadrature.half_width >= math.pi / 2):
            return system, trajectory, start_height, restarts, 0 if frames is None else frames.frames
        half_width = min(math.pi / 2, WINDOW_GROWTH * system.quadrature.half_width)
        restarts += 1


def _thermal_roughness(q0, p0, system, table):
    """Six standard deviations of the thermal rim displacement, sqrt(sum A^2 (C^2 + S^2) / 2).

    A = each mode's amplitude; with random phases the rim height at any angle is a sum of
    many independent terms. The window check in run_impact catches the rare exceedance.
    """
    amplitude_sq = q0**2 + (p0 / (system.modal_mass * system.omega))**2
    return 6.0 * math.sqrt(0.5 * float(amplitude_sq @ (table.rim_radial**2 + table.rim_tangential**2)))


def _start_height(system, q0, stop_energy):
    """y0 where the wall energy of the whole disk is stop_energy = gap_tolerance M v^2 / 2.

    V depends on y0 only through exp(-a y0), so V(y0) = V(R) exp(-a (y0 - R)) exactly.
    """
    touching = hamiltonian.wall_energy(system.radius, q0, system)
    return system.radius + math.log(touching / stop_energy) / system.wall_decay


def _impact_result(scene, table, selection, system, trajectory, start_height, estimate, restarts, q0):
    series = trajectory.series
    velocity = float(scene.impact_velocity)
    radius = system.radius
    internal = hamiltonian.internal_energy(trajectory.final.q, trajectory.final.p, system)
    settings = {
        "poisson_ratio": table.sigma,
        "young": hamiltonian.YOUNG,
        "density": hamiltonian.DENSITY,
        "disk_mass": system.mass,
        "mode_count": len(table),
        "mode_selection": selection,
        "n_max": int(table.n.max()),
        "kR_max": float(table.kr.max()),
        "kR_box": float(table.kr_max),
        "gap": start_height - radius,
        "start_height": start_height,
        "quadrature": "midpoint",
        "quadrature_points": system.quadrature.points,
        "quadrature_spacing": system.quadrature.spacing,
        "window_half_width": system.quadrature.half_width,
        "window_restarts": restarts,
        "window_edge_share": trajectory.max_edge_share,
        "compression_estimate": estimate,
        "integrator": INTEGRATORS[scene.integrator],
        "thermal_energy_per_mode": thermal.thermal_energy(scene.temperature, system.mass),
        "model_a_points": thermal.MODEL_A_POINTS,
        "temperature_points": thermal.MODEL_A_POINTS,
        "contact_force_fraction": contact.CONTACT_FORCE_FRACTION,
    }
    results = {
        "max_indentation": float(np.max(series["indentation"])) / radius,
        "min_rim_gap": float(np.min(series["rim_gap"])) / radius,
        "internal_energy_after": internal / (0.5 * system.mass * velocity**2),
    }
    units = {"young": "Y", "density": "Y / c^2", "disk_mass": "rho R^2", "kR_max": "1", "kR_box": "1",
             "gap": "R", "start_height": "R", "quadrature_spacing": "rad", "window_half_width": "rad",
             "compression_estimate": "R", "thermal_energy_per_mode": "Y R^2",
             "max_indentation": "R", "min_rim_gap": "R", "internal_energy_after": "M v^2 / 2"}
    return ImpactResult(
        cor=float(trajectory.final.p0 / (system.mass * velocity)),
        contact_time=float(contact.contact_time(series["time"], series["force"])),
        max_compression=(radius - trajectory.min_y0) / radius,
        max_force=trajectory.max_force / (hamiltonian.YOUNG * radius),
        energy_drift=float(series["energy"][-1]),
        energy_drift_max=float(trajectory.max_drift),
        steps=int(trajectory.steps),
        series={
            "time": series["time"],
            "compression": (radius - series["y0"]) / radius,
            "indentation": series["indentation"] / radius,
            "rim_gap": series["rim_gap"] / radius,
            "force": series["force"] / (hamiltonian.YOUNG * radius),
            "velocity": series["p0"] / (system.mass * velocity),
            "energy": series["energy"],
        },
        configuration=_rim_configuration(table, q0, trajectory.final.q, radius),
        settings=settings,
        results=results,
        units=units,
    )


def _rim_configuration(table, q_initial, q_final, radius):
    """RIM_POINTS rim points before and after, centred on the centre of mass, in R.

    phi from the downward vertical: the undeformed point is R (sin phi, -cos phi), moved by
    u_r e_r + u_phi e_phi with u_r = sum Q C cos n phi, u_phi = sum Q S sin n phi.
    """
    phi = np.linspace(-math.pi, math.pi, RIM_POINTS, endpoint=False)
    orders = np.arange(int(table.n.max()) + 1 if len(table) else 1)[:, None]
    # cos n phi and sin n phi of each mode, as rows of one table per order n (the same
    # numbers as evaluating them mode by mode, at a few percent of the cost)
    cos_n, sin_n = np.cos(orders * phi)[table.n], np.sin(orders * phi)[table.n]
    e_r = np.stack([np.sin(phi), -np.cos(phi)], axis=1)
    e_phi = np.stack([np.cos(phi), np.sin(phi)], axis=1)

    def points(q):
        u_r = (q * table.rim_radial) @ cos_n
        u_phi = (q * table.rim_tangential) @ sin_n
        return (radius + u_r)[:, None] * e_r + u_phi[:, None] * e_phi

    return Configuration(points(q_initial), points(q_final), radius=radius)


@contextlib.contextmanager
def _one_blas_thread():
    """Limit BLAS to one thread while integrating (small mat-vecs: threads only cost)."""
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # optional: without it BLAS keeps its own setting
        yield
        return
    with threadpool_limits(limits=1, user_api="blas"):
        yield
