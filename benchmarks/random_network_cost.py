"""What a random network disk costs beside the triangular one, in one run (issue 21).

    .venv/bin/python benchmarks/random_network_cost.py [--radius 20] [--velocity 0.1] [--seeds 3]
                                                       [--repeats 3] [--out results/bench/random_network_cost.json]

For the triangular disk and each network seed of the random one: the seconds to build the disk
(diskimpact.network.disks, uncached), and one model A impact at the paper's step (the whole
Model.run: its data file, the deck, the result), the fastest of `repeats`, with its steps and
the point-steps per second. One core (the numerical libraries' threads off).
"""

import argparse
import json
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.network.lattice import build_disk  # noqa: E402
from diskimpact.network.random_network import build_random_disk  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402


def timed(function, repeats):
    """(the fastest wall seconds of `repeats` calls, the last call's result)."""
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return best, result


def measure(radius, velocity, seeds, repeats):
    rows = []
    disks = [("triangular", None)] + [("random", seed) for seed in range(1, seeds + 1)]
    for lattice, seed in disks:
        build = (lambda: build_disk(radius)) if seed is None else (lambda: build_random_disk(radius, seed))
        build_seconds, disk = timed(build, repeats)
        fields = {} if seed is None else {"lattice": "random", "network_seed": seed}
        scene = Scene(model="A", impact_velocity=velocity, radius=radius, **fields)
        scene.spec.run(scene)   # warm: LAMMPS loaded, the data file written once per process
        run_seconds, result = timed(lambda: scene.spec.run(scene), repeats)
        rows.append({"lattice": lattice, "network_seed": seed, "points": disk.n_points, "bonds": len(disk.bonds),
                     "build_seconds": build_seconds, "impact_seconds": run_seconds, "steps": result.steps,
                     "cor": result.cor, "point_steps_per_second": disk.n_points * result.steps / run_seconds})
        print(f"{lattice} {seed or ''}: {disk.n_points} points, build {build_seconds:.2f} s, impact "
              f"{run_seconds:.2f} s ({result.steps} steps, COR {result.cor:.4f})", flush=True)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--radius", type=int, default=20)
    parser.add_argument("--velocity", type=float, default=0.1)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path, default=Path("results/bench/random_network_cost.json"))
    args = parser.parse_args()
    start = time.perf_counter()
    rows = measure(args.radius, args.velocity, args.seeds, args.repeats)
    triangular = rows[0]
    random = rows[1:]
    summary = {
        "what": "the random network disk's build and one model A impact at the paper's step, beside the "
                "triangular disk's, one core, fastest of the repeats",
        "radius": args.radius, "velocity": args.velocity, "dt": Scene(model="A", impact_velocity=args.velocity).dt,
        "rows": rows,
        "random_over_triangular": {
            "build": sum(r["build_seconds"] for r in random) / len(random) / triangular["build_seconds"],
            "impact": sum(r["impact_seconds"] for r in random) / len(random) / triangular["impact_seconds"],
            "point_steps_per_second": sum(r["point_steps_per_second"] for r in random) / len(random)
            / triangular["point_steps_per_second"]},
        "machine": platform.machine(), "commit": git_commit(), "versions": software_versions(),
        "date": time.strftime("%Y-%m-%d"), "seconds": time.perf_counter() - start,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(summary, indent=1) + "\n")
    print(f"wrote {args.out}: random / triangular build {summary['random_over_triangular']['build']:.0f}x, "
          f"impact {summary['random_over_triangular']['impact']:.2f}x")


if __name__ == "__main__":
    main()
