"""Does a symplectic scheme earn its keep? Long-run energy error of model B's integrators.

    .venv/bin/python benchmarks/integrator_drift.py [--modes 40] [--duration 500] [--dt 0.005]
                                                    [--out results/bench/integrator_drift.json]

A single impact ends before an energy drift could show, so this keeps the wall in play: a
toy spring U = K (y0 - R)^2 / 2 pulls the disk's centre of mass down onto model B's wall
(K = M omega_s^2, omega_s = 1 c/R), added to the wall energy through the steppers' wall_forces
argument. Dropped from rest at y0 = R + drop, the disk hits the wall at about omega_s drop
(0.1 c), bounces, is pulled back, and so on for --duration R/c (about 80 contacts, 10^5
steps at dt = 0.005): the same modes, wall and loop (run_until) as an impact, T = 0.

Each scheme runs twice: at equal cost, i.e. equal wall-force evaluations per unit time
(strang does 1 a step, yoshida4 3, rk4 4, counted here, so their steps are dt, 3 dt and 4 dt),
and at equal dt. Reported per run: the relative energy error (H - H0)/H0 against time (the
.png), a straight-line fit of it (slope in 1/(R/c), and slope * duration, the fitted drift),
the scatter about that line, the largest |error| in the first and the last tenth of the run,
the behaviour ("secular drift" where the fitted drift exceeds three times the scatter, else
"bounded oscillation") and the wall seconds.
"""

import argparse
import json
import math
import os
import platform
from pathlib import Path
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import numpy as np  # noqa: E402

from diskimpact import defaults  # noqa: E402
from diskimpact.modal import hamiltonian, integrate, mode_tables, modes, rim  # noqa: E402
from diskimpact.modal.modal_model import MODAL_WALL_DECAY  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402

INTEGRATORS = ("strang", "yoshida4", "rk4")
SPRING_FREQUENCY = 1.0   # omega_s (c/R) of the confining spring on y0
DROP = 0.1               # start height above y0 = R (R): impacts at about omega_s DROP
SAMPLE_INTERVAL = 0.5    # R/c between energy samples


def confined(wall_forces, stiffness, rest_height):
    """wall_forces plus the spring U = K (y0 - rest_height)^2 / 2 on the centre of mass:
    (V + U, -dV/dy0 - K (y0 - rest_height), -dV/dQ, edge share)."""

    def forces(y0, q, system):
        energy, force_y, force_q, edge = wall_forces(y0, q, system)
        stretch = y0 - rest_height
        return energy + 0.5 * stiffness * stretch * stretch, force_y - stiffness * stretch, force_q, edge

    return forces


class Counted:
    """A wall_forces that counts its calls."""

    def __init__(self, wall_forces):
        self.wall_forces, self.calls = wall_forces, 0

    def __call__(self, y0, q, system):
        self.calls += 1
        return self.wall_forces(y0, q, system)


class Bounces:
    """Observer: counts contacts (p0 turning from down to up) and the largest edge share."""

    def __init__(self):
        self.count, self.falling, self.max_edge_share = 0, True, 0.0

    def observe(self, index, state, wall, last):
        if self.falling and state.p0 > 0:
            self.count += 1
        self.falling = state.p0 <= 0
        self.max_edge_share = max(self.max_edge_share, wall[3])


def toy_system(mode_count):
    """Model B's modes and wall (the paper's a, V0) with a window wide enough for the bounces."""
    table = mode_tables.select_modes(mode_count, defaults.POISSON_RATIO)
    mass = hamiltonian.disk_mass()
    wall_decay = MODAL_WALL_DECAY
    speed = 1.5 * SPRING_FREQUENCY * DROP  # the window of a faster impact: a margin
    half_width = rim.window_half_width(rim.quasistatic_compression(speed, mass), 0.0, wall_decay)
    return table, hamiltonian.build_system(table, wall_decay, defaults.WALL_STRENGTH_RATIO * wall_decay,
                                           half_width)


def run_drift(integrator, system, dt, duration, wall_forces):
    """One long run; returns the sampled (time, relative energy error) and the run's numbers."""
    counted = Counted(wall_forces)
    state = hamiltonian.State(system.radius + DROP, 0.0, np.zeros(system.modes), np.zeros(system.modes))
    wall = counted(state.y0, state.q, system)
    energy0 = integrate.total_energy(state, wall, system)
    steps = int(round(duration / dt))

    def measure(index, state, wall):
        return index * dt, (integrate.total_energy(state, wall, system) - energy0) / energy0

    sampler = integrate.Sampler(("time", "error"), measure)
    bounces = Bounces()
    every = integrate.Every(max(1, int(round(SAMPLE_INTERVAL / dt))), (sampler.observe,))
    step = integrate.make_integrator_step(integrator, system, dt, counted)
    started = time.perf_counter()
    with np.errstate(over="ignore", invalid="ignore"):
        integrate.run_until(state, wall, step, lambda index, state, wall: index >= steps,
                            (every.observe, bounces.observe))
    seconds = time.perf_counter() - started
    series = sampler.series()
    return series, {"integrator": integrator, "dt": dt, "steps": steps, "wall_evaluations": counted.calls,
                    "wall_evaluations_per_step": (counted.calls - 1) / steps, "wall_seconds": seconds,
                    "contacts": bounces.count, "max_edge_share": bounces.max_edge_share,
                    **drift_fit(series["time"], series["error"])}


def drift_fit(times, errors):
    """Straight-line fit of the energy error and what it says: bounded or secular."""
    finite = bool(np.all(np.isfinite(errors)))
    if not finite:
        return {"finite": False, "behaviour": "blew up"}
    slope, offset = np.polyfit(times, errors, 1)
    scatter = float(np.std(errors - (slope * times + offset)))
    tenth = max(1, len(times) // 10)
    drift = float(slope * (times[-1] - times[0]))
    return {"finite": True, "slope_per_time": float(slope), "fitted_drift": drift,
            "scatter": scatter, "max_abs_error": float(np.max(np.abs(errors))),
            "first_tenth_max_abs_error": float(np.max(np.abs(errors[:tenth]))),
            "last_tenth_max_abs_error": float(np.max(np.abs(errors[-tenth:]))),
            "behaviour": "secular drift" if abs(drift) > 3.0 * scatter else "bounded oscillation"}


def plot(comparisons, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(comparisons), figsize=(11, 4), sharey=True)
    for ax, (name, runs) in zip(axes, comparisons.items()):
        for series, summary in runs:
            ax.semilogy(series["time"], np.abs(series["error"]) + 1e-18, lw=0.7,
                        label=f"{summary['integrator']}, dt = {summary['dt']:g} "
                              f"({summary['behaviour']})")
        ax.set_title(name.replace("_", " "))
        ax.set_xlabel("t (R/c)")
        ax.legend(fontsize=7)
    axes[0].set_ylabel("|H - H0| / H0")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog="\n".join(__doc__.splitlines()[4:]))
    parser.add_argument("--modes", type=int, default=40, help="mode count (the N lowest; default 40)")
    parser.add_argument("--duration", type=float, default=500.0, help="run length, R/c (default 500)")
    parser.add_argument("--dt", type=float, default=0.005,
                        help="strang's step and the equal-dt step, R/c (default 0.005)")
    parser.add_argument("--out", type=Path, default=Path("results/bench/integrator_drift.json"),
                        help="report; the figure goes beside it as .png")
    args = parser.parse_args()

    table, system = toy_system(args.modes)
    stiffness = system.mass * SPRING_FREQUENCY**2
    wall_forces = confined(hamiltonian.wall_forces, stiffness, system.radius)
    per_step = {"strang": 1, "yoshida4": 3, "rk4": 4}
    plans = {"equal_wall_evaluations": [(name, per_step[name] * args.dt) for name in INTEGRATORS],
             "equal_dt": [(name, args.dt) for name in INTEGRATORS]}
    comparisons, done = {}, {}
    for comparison, plan in plans.items():
        comparisons[comparison] = []
        for name, dt in plan:
            if (name, dt) not in done:  # strang at dt is in both comparisons: run it once
                done[name, dt] = run_drift(name, system, dt, args.duration, wall_forces)
            series, summary = done[name, dt]
            comparisons[comparison].append((series, summary))
            print(f"{comparison:23s} {name:8s} dt = {dt:<6g} {summary['steps']:7d} steps "
                  f"{summary['wall_evaluations']:7d} wall evals {summary['wall_seconds']:6.1f} s  "
                  f"slope {summary.get('slope_per_time', math.nan):+.2e}/(R/c)  "
                  f"max |dE/E| {summary.get('max_abs_error', math.nan):.1e}  {summary['behaviour']}",
                  flush=True)
    report = {
        "benchmark": "model B long-run energy error: a spring on y0 keeps the disk bouncing on the wall",
        "system": {"modes": args.modes, "mode_count": len(table), "wall_decay": system.wall_decay,
                   "wall_strength": system.wall_strength, "quadrature_points": system.quadrature.points,
                   "window_half_width": system.quadrature.half_width,
                   "spring_stiffness": stiffness, "spring_rest_height": system.radius,
                   "start_height": system.radius + DROP, "duration": args.duration,
                   "sample_interval": SAMPLE_INTERVAL},
        "units": {"dt": "R/c", "duration": "R/c", "slope_per_time": "1 / (R/c)", "wall_seconds": "s",
                  "spring_stiffness": "Y", "wall_strength": "Y R^2 per radian of rim",
                  "wall_decay": "1 / R", "start_height": "R", "spring_rest_height": "R",
                  "window_half_width": "rad", "sample_interval": "R/c"},
        "comparisons": {name: [summary for _, summary in runs] for name, runs in comparisons.items()},
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "versions": software_versions(),
        "commit": git_commit(),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    figure = args.out.with_suffix(".png")
    plot(comparisons, figure, f"model B, {len(table)} modes, spring-confined bounces on the wall "
                              f"(a = {system.wall_decay:g}/R), {args.duration:g} R/c")
    print(f"wrote {args.out} and {figure}")


if __name__ == "__main__":
    main()
