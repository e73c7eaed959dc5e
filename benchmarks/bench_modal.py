"""Model B cost: one v = 0.1 c impact with 1189 modes on one core, and the mode table's cost.

    .venv/bin/python benchmarks/bench_modal.py [--repeats 5] [--modes 1189] [--velocity 0.1]
                                               [--out results/bench/model_b_impact.json]

Reported: the one-off mode-table computation (uncached build) and a cached load, the whole
run_impact wall time (best of --repeats, the least disturbed by other load), and a breakdown
of one more run: the wall-force evaluations (rim harmonics, exp, back-projection) against the
rest (exact free rotations of the modes, kicks, sampling, set-up).
"""

import argparse
import json
import os
import platform
from pathlib import Path
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.impact import run_impact  # noqa: E402
from diskimpact.modal import integrate, modes  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

TARGET_SECONDS = 2.0  # one impact, table cached (issue 3)


def table_cost(mode_count):
    box = modes.paper_truncation(mode_count)
    started = time.perf_counter()
    if box is not None:
        modes.build_table(1.0 / 3.0, box[0], float(box[1]))
    else:
        modes.lowest_modes(mode_count, 1.0 / 3.0, use_cache=False)
    build = time.perf_counter() - started
    modes.select_modes(mode_count, 1.0 / 3.0)  # make sure the cache holds it
    started = time.perf_counter()
    table = modes.select_modes(mode_count, 1.0 / 3.0)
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--modes", type=int, default=1189)
    parser.add_argument("--velocity", type=float, default=0.1)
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
