"""Model B: the Gerl-Zippelius modal continuum disk (NumPy/SciPy only).

    run_impact(scene, out_prefix=None) -> diskimpact.record.ImpactRecord

modes.py (the free modes of the disk), rim.py (rim height and wall quadrature),
hamiltonian.py (energy and forces), integrate.py (fourth-order symplectic steps),
thermal.py (equipartition initial state). Units: R = 1, c = sqrt(Y/rho) = 1 with
rho = Y = 1 (M = pi, energies in Y R^2, forces in Y R, per unit thickness).

The wall: V0 = a/2 read as Y R^2 per radian, a = 500/R. A rim loaded with force f per radian
floats ln(a V0 / f) / a above y = 0, about 0.03 R here, so h = R - y0 (the record's
max_compression, as the spec defines it) is h = indentation - rim height, and is negative
below v ~ 0.015 c. The series also hold the indentation -u_r(R, 0) (the disk's own
compression, what the Hertz law is about) and the rim's lowest height. The wall's stiffness
a F (F the force) equals the disk's, ~ pi Y / ln(4R/h), near F ~ 1e-3 Y R (v ~ 0.002 c):
below that the exponential wall, not the disk, sets the contact.
"""

import contextlib
import math
from pathlib import Path
import time

import numpy as np

from .. import contact, defaults
from ..record import ImpactRecord, git_commit, require_finite, software_versions
from ..scene import SceneError
from . import hamiltonian, integrate, modes, rim, thermal

__all__ = ["run_impact"]

INTEGRATORS = {4: "Yoshida 4th-order composition of Strang splitting (exact free modes, wall kicks)",
               2: "Strang splitting, 2nd order (exact free modes, wall kicks)"}
WINDOW_GROWTH = 2.0  # a window found too narrow is redone this much wider (at most pi/2)


def run_impact(scene, out_prefix=None, *, spacing=None, order=4, table=None):
    """Run one model B impact of `scene` (a diskimpact.scene.Scene); return its ImpactRecord.

    out_prefix: write the time series to <out_prefix>.npz (time R/c, compression h/R,
    force F/(Y R), velocity v_cm/v_i, energy (H - H0)/H0, indentation -u_r(R, 0)/R,
    rim_gap min y(phi)/R); None writes nothing.
    Knobs for cost-against-accuracy studies (the paper's settings are the defaults):
    spacing (rad) of the rim quadrature (None: rim.default_spacing), order of the integrator
    (4: Yoshida, 2: Strang), table (a modes.ModeTable) instead of the one scene.modes selects.
    Raises SceneError for a scene model B cannot run, InstabilityError if the run goes
    unstable, ContactNotOverError if contact is not over after scene.max_steps.
    """
    if scene.model != "B":
        raise SceneError(f"diskimpact.modal runs model B, got model {scene.model!r}")
    started = time.perf_counter()
    selection = "given table" if table is not None else (
        "paper box" if modes.paper_truncation(scene.modes) else "lowest frequencies")
    if table is None:
        table = modes.select_modes(scene.modes, defaults.POISSON_RATIO)
    mass = hamiltonian.disk_mass()
    stop_energy = scene.gap_tolerance * 0.5 * mass * scene.impact_velocity**2
    probe = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength, 0.1)
    q0, p0 = thermal.thermal_modes(scene.temperature, probe, scene.seed)
    estimate = rim.quasistatic_compression(scene.impact_velocity, mass, table.sigma)
    roughness = _thermal_roughness(q0, p0, probe, table)
    half_width = rim.window_half_width(estimate, roughness, scene.wall_decay)
    margin = roughness if scene.temperature > 0 else 0.0
    system, trajectory, start_height, restarts = _run_widening_window(
        scene, table, q0, p0, stop_energy, half_width, spacing, order, margin)
    record = _build_record(scene, table, selection, system, trajectory, start_height, estimate,
                           restarts, order, time.perf_counter() - started)
    if out_prefix is not None:
        record.outputs = _save_series(Path(out_prefix), trajectory, scene.impact_velocity, system)
    return record


def _run_widening_window(scene, table, q0, p0, stop_energy, half_width, spacing, order, margin):
    """Integrate the impact; redo it on a wider window while the window's ends carry more
    than rim.EDGE_TOLERANCE of the wall integral (at pi/2 the window is the whole lower rim,
    the model's own integral). Returns (system, trajectory, start height, restarts).

    margin (R) raises the start above the height where the wall energy is negligible, so that
    thermal rim motion cannot reach the wall early; with a margin the contact is only over
    once the disk is back at its start height."""
    restarts = 0
    while True:
        system = hamiltonian.build_system(table, scene.wall_decay, scene.wall_strength, half_width,
                                          spacing)
        start_height = _start_height(system, q0, stop_energy) + margin
        state = hamiltonian.State(start_height, -system.mass * scene.impact_velocity, q0, p0)
        with _one_blas_thread():
            trajectory = integrate.run_impact_dynamics(
                system, state, scene.dt, stop_energy, sample_every=scene.sample_every,
                max_steps=scene.max_steps, drift_bound=scene.energy_drift_bound, order=order,
                return_height=start_height if margin > 0 else None)
        if (trajectory.max_edge_share <= rim.EDGE_TOLERANCE
                or system.quadrature.half_width >= math.pi / 2):
            return system, trajectory, start_height, restarts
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


def _build_record(scene, table, selection, system, trajectory, start_height, estimate, restarts,
                  order, wall_seconds):
    series = trajectory.series
    velocity = float(scene.impact_velocity)
    cor = trajectory.final.p0 / (system.mass * velocity)
    drift = float(series["energy"][-1])
    require_finite(cor=cor, drift=drift, drift_max=trajectory.max_drift,
                   max_force=trajectory.max_force)
    contact_duration = contact.contact_time(series["time"], series["force"])
    internal = hamiltonian.internal_energy(trajectory.final.q, trajectory.final.p, system)
    params = scene.to_dict() | {
        "wall_strength": scene.wall_strength,
        "poisson_ratio": table.sigma,
        "young": hamiltonian.YOUNG,
        "density": hamiltonian.DENSITY,
        "disk_mass": system.mass,
        "mode_count": len(table),
        "mode_selection": selection,
        "n_max": int(table.n.max()),
        "kR_max": float(table.kr.max()),
        "kR_box": float(table.kr_max),
        "gap": start_height - system.radius,
        "start_height": start_height,
        "quadrature": "midpoint",
        "quadrature_points": system.quadrature.points,
        "quadrature_spacing": system.quadrature.spacing,
        "window_half_width": system.quadrature.half_width,
        "window_restarts": restarts,
        "window_edge_share": trajectory.max_edge_share,
        "compression_estimate": estimate,
        "integrator": INTEGRATORS[order],
        "thermal_energy_per_mode": thermal.thermal_energy(scene.temperature, system.mass),
        "model_a_points": thermal.MODEL_A_POINTS,
        "contact_force_fraction": contact.CONTACT_FORCE_FRACTION,
    }
    extra = {
        "max_indentation": float(np.max(series["indentation"])) / system.radius,
        "min_rim_gap": float(np.min(series["rim_gap"])) / system.radius,
        "internal_energy_after": internal / (0.5 * system.mass * velocity**2),
    }
    return ImpactRecord(
        model="B",
        params=params,
        cor=float(cor),
        contact_time=float(contact_duration),
        contact_time_lattice=None,
        max_compression=(system.radius - trajectory.min_y0) / system.radius,
        max_force=trajectory.max_force / (hamiltonian.YOUNG * system.radius),
        energy_drift=drift,
        energy_drift_max=float(trajectory.max_drift),
        steps=int(trajectory.steps),
        wall_seconds=float(wall_seconds),
        versions=software_versions(),
        commit=git_commit(),
        extra=extra,
    )


def _save_series(prefix, trajectory, velocity, system):
    series = trajectory.series
    prefix.parent.mkdir(parents=True, exist_ok=True)
    path = prefix.with_name(prefix.name + ".npz")
    np.savez_compressed(
        path,
        time=series["time"],
        compression=(system.radius - series["y0"]) / system.radius,
        force=series["force"] / (hamiltonian.YOUNG * system.radius),
        velocity=series["p0"] / (system.mass * velocity),
        energy=series["energy"],
        indentation=series["indentation"] / system.radius,
        rim_gap=series["rim_gap"] / system.radius,
    )
    return {"series": path.name}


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
