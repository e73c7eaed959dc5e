"""Model B cost: one v = 0.1 c impact with 1189 modes on one core, and the mode table's cost.

    .venv/bin/python benchmarks/bench_modal.py [--repeats 5] [--modes 1189] [--velocity 0.1]
                                               [--cost-modes 437] [--dts 0.005 0.01 0.02]
                                               [--integrators yoshida4 strang rk4] [--processes 5]
                                               [--out results/bench/model_b_impact.json]

Reported: the one-off mode-table computation (uncached build) and a cached load, the whole
run_impact wall time (best of --repeats, the least disturbed by other load), and a breakdown
of one more run: the wall-force evaluations (rim harmonics, exp, back-projection) against the
rest (exact free rotations of the modes, kicks, sampling, set-up). Then, at --cost-modes and
--velocity: the in-process cost of one impact (best of --repeats, after a first one) for each
integrator and dt, also for a velocity the process has not run yet (the window's Hertz estimate
is kept per velocity), and the first impact's extra cost in a fresh process (what every workflow
job pays: imports on the impact path, the mode table), first minus the best later impact,
over --processes fresh processes, with the table cache warm and with an empty one.
"""

import argparse
import itertools
import json
import os
import platform
from pathlib import Path
import subprocess
import sys
import tempfile
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.modal import integrate, mode_tables, modes  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

TARGET_SECONDS = 2.0  # one impact, table cached (issue 3)


def table_cost(mode_count):
    box = mode_tables.paper_truncation(mode_count)
    started = time.perf_counter()
    if box is not None:
        modes.build_table(1.0 / 3.0, box[0], float(box[1]))
    else:
        mode_tables.lowest_modes(mode_count, 1.0 / 3.0, use_cache=False)
    build = time.perf_counter() - started
    table = mode_tables.select_modes(mode_count, 1.0 / 3.0)  # make sure the cache holds it
    started = time.perf_counter()  # a read from the disk cache (select_modes keeps it after)
    if box is not None:
        mode_tables.mode_table(1.0 / 3.0, box[0], float(box[1]))
    else:
        mode_tables.lowest_modes(mode_count, 1.0 / 3.0)
    return table, build, time.perf_counter() - started


def breakdown(scene):
    """Where one run's time goes: the wall-force calls, timed inside a real run, and the rest
    (exact free rotations, kicks, sampling, set-up)."""
    spent = {"calls": 0, "seconds": 0.0}
    original = integrate.wall_forces

    def timed(*args):
        started = time.perf_counter()
        result = original(*args)
        spent["seconds"] += time.perf_counter() - started
        spent["calls"] += 1
        return result

    integrate.wall_forces = timed
    try:
        record = run_impact(scene)
    finally:
        integrate.wall_forces = original
    return {"wall_seconds": record.wall_seconds, "wall_force_calls": spent["calls"],
            "wall_force_seconds": spent["seconds"],
            "seconds_per_wall_force": spent["seconds"] / spent["calls"],
            "rest_seconds": record.wall_seconds - spent["seconds"]}


def impact_costs(mode_count, velocity, dts, integrators, repeats):
    """In-process seconds of one impact per integrator and dt: best of `repeats` after a first."""
    costs, unseen = [], itertools.count(1)
    for integrator in integrators:
        for dt in dts:
            scene = Scene(model="B", impact_velocity=velocity, modes=mode_count, dt=dt,
                          integrator=integrator)
            run_impact(scene)
            seconds, record = [], None
            for _ in range(repeats):
                started = time.perf_counter()
                record = run_impact(scene)
                seconds.append(time.perf_counter() - started)
            fresh = []  # v (1 + k 1e-9): what a process pays for a velocity it has not run yet
            for _ in range(repeats):
                started = time.perf_counter()
                run_impact(scene.with_(impact_velocity=velocity * (1 + next(unseen) * 1e-9)))
                fresh.append(time.perf_counter() - started)
            costs.append({"integrator": integrator, "dt": dt, "steps": record.steps, "cor": record.cor,
                          "best_seconds": min(seconds), "seconds": [round(t, 4) for t in seconds],
                          "best_seconds_new_velocity": min(fresh)})
            print(f"  {mode_count} modes, {integrator:8s} dt = {dt:<6g} {record.steps:5d} steps: "
                  f"{min(seconds) * 1e3:6.1f} ms (new velocity {min(fresh) * 1e3:6.1f} ms)  "
                  f"COR {record.cor!r}", flush=True)
    return costs


# A fresh process that imports what a workflow job (the CLI) has imported before its impact,
# then times its first impact and three later ones (argv: modes, velocity).
FIRST_CALL_PROBE = """
import json, sys, time
from diskimpact.runner import run_impact
from diskimpact.scene import Scene
scene = Scene(model="B", impact_velocity=float(sys.argv[2]), modes=int(sys.argv[1]), dt=0.01)
seconds = []
for _ in range(4):
    started = time.perf_counter()
    run_impact(scene)
    seconds.append(time.perf_counter() - started)
print(json.dumps({"first": seconds[0], "later": min(seconds[1:])}))
"""


def first_call_costs(mode_count, velocity, processes):
    """The first impact's extra seconds in fresh processes, table cache warm and empty."""
    command = [sys.executable, "-c", FIRST_CALL_PROBE, str(mode_count), str(velocity)]
    report = {}
    for cache in ("warm", "empty"):
        extras = []
        for _ in range(processes):
            with tempfile.TemporaryDirectory() as empty:
                environment = dict(os.environ, **({"DISKIMPACT_CACHE": empty} if cache == "empty" else {}))
                done = subprocess.run(command, check=True, capture_output=True, text=True, env=environment)
            times = json.loads(done.stdout.strip().splitlines()[-1])
            extras.append(times["first"] - times["later"])
        report[f"cache_{cache}"] = {"best_extra_seconds": min(extras),
                                    "median_extra_seconds": sorted(extras)[len(extras) // 2],
                                    "extra_seconds": [round(t, 4) for t in extras]}
        print(f"  first impact in a fresh process, cache {cache}: +{min(extras):.3f} s "
              f"(median +{sorted(extras)[len(extras) // 2]:.3f} s)", flush=True)
    return report


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--modes", type=int, default=1189)
    parser.add_argument("--velocity", type=float, default=0.1)
    parser.add_argument("--cost-modes", type=int, default=437, help="mode count of the cost table")
    parser.add_argument("--dts", type=float, nargs="+", default=[0.005, 0.01, 0.02])
    parser.add_argument("--integrators", nargs="+", default=["yoshida4", "strang", "rk4"])
    parser.add_argument("--processes", type=int, default=5, help="fresh processes for the first call")
    parser.add_argument("--out", type=Path, default=Path("results/bench/model_b_impact.json"))
    args = parser.parse_args()

    _, build_seconds, load_seconds = table_cost(args.modes)
    scene = Scene(model="B", impact_velocity=args.velocity, modes=args.modes)
    runs = [run_impact(scene) for _ in range(args.repeats)]
    best = min(runs, key=lambda record: record.wall_seconds)
    report = {
        "benchmark": "model B one impact, one core (BLAS threads = 1), mode table cached",
        "impact_velocity": args.velocity,
        "modes": args.modes,
        "mode_count": best.settings["mode_count"],
        "quadrature_points": best.settings["quadrature_points"],
        "steps": best.steps,
        "cor": best.cor,
        "energy_drift": best.energy_drift,
        "energy_drift_max": best.energy_drift_max,
        "wall_seconds": [round(record.wall_seconds, 4) for record in runs],
        "best_wall_seconds": best.wall_seconds,
        "target_seconds": TARGET_SECONDS,
        "meets_target": best.wall_seconds <= TARGET_SECONDS,
        "mode_table_build_seconds": build_seconds,
        "mode_table_cached_load_seconds": load_seconds,
        "breakdown": breakdown(scene),
        "impact_cost": {"modes": args.cost_modes, "impact_velocity": args.velocity,
                        "runs": impact_costs(args.cost_modes, args.velocity, args.dts, args.integrators,
                                             args.repeats)},
        "first_impact_extra": {"modes": args.cost_modes, "impact_velocity": args.velocity, "dt": 0.01,
                               **first_call_costs(args.cost_modes, args.velocity, args.processes)},
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "versions": software_versions(),
        "commit": git_commit(),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    parts = report["breakdown"]
    print(f"v = {args.velocity} c, {report['mode_count']} modes, {best.steps} steps: "
          f"{best.wall_seconds:.3f} s (target {TARGET_SECONDS} s); table build {build_seconds:.2f} s, "
          f"cached load {load_seconds * 1e3:.1f} ms")
    print(f"  timed run {parts['wall_seconds']:.3f} s: wall forces {parts['wall_force_seconds']:.3f} s "
          f"({parts['seconds_per_wall_force'] * 1e6:.1f} us x {parts['wall_force_calls']}), "
          f"rest {parts['rest_seconds']:.3f} s")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
