"""Model A throughput: mass-point steps per wall second of whole R = 20 impacts on one core.

    .venv/bin/python benchmarks/bench_model_a.py [--repeats 3] [--out results/bench/model_a_throughput.json]

The wall time is that of the whole run_impact call: writing the files, LAMMPS set-up, the
run, reading the outputs. The best of --repeats is reported (the least disturbed by other load).
"""

import argparse
import json
import os
import platform
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

TARGET = 30e6  # mass-point steps per second, issue 2


def measure(velocity, repeats):
    runs = [run_impact(Scene(model="A", impact_velocity=velocity, radius=20)) for _ in range(repeats)]
    best = min(runs, key=lambda record: record.wall_seconds)
    points = best.settings["n_points"]
    return {
        "impact_velocity": velocity,
        "radius": 20,
        "n_points": points,
        "steps": best.steps,
        "wall_seconds": [round(record.wall_seconds, 4) for record in runs],
        "best_wall_seconds": best.wall_seconds,
        "point_steps_per_second": best.steps * points / best.wall_seconds,
        "cor": best.cor,
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path, default=Path("results/bench/model_a_throughput.json"))
    args = parser.parse_args()
    cases = [measure(velocity, args.repeats) for velocity in (0.1, 0.01)]
    report = {
        "benchmark": "model A whole-run throughput, one core",
        "target_point_steps_per_second": TARGET,
        "cases": cases,
        "meets_target": all(case["point_steps_per_second"] >= TARGET for case in cases),
        "machine": {"cpu": platform.processor() or platform.machine(), "cores": os.cpu_count()},
        "versions": software_versions(),
        "commit": git_commit(),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    for case in cases:
        print(f"v = {case['impact_velocity']:<5} c: {case['steps']} steps x {case['n_points']} points "
              f"in {case['best_wall_seconds']:.2f} s = {case['point_steps_per_second'] / 1e6:.1f} M point-steps/s")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
