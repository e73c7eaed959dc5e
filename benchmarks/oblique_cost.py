"""What one oblique impact on the target block costs at R = 20 (issue 22), in one run.

    .venv/bin/python benchmarks/oblique_cost.py [--radius 20] [--angle 45] [--speed 0.1]
                                                [--tolerance 1e-3] [--out results/bench/oblique_cost.json]

Model A, T = 0, |v| = speed at `angle` from the normal, on the default block (8R x 2R, k_w = k_d)
and, for comparison, on the rigid flat wall at the same scene: at the paper's step, at 4 times it,
and at the step --tolerance chooses (the block: base A_block_R4; the wall: A_R20; both at the
normal speed). Each run's wall seconds, steps, its COR and its point-steps per second (the block's
sites counted), and what the tolerance chose. One core.
"""

import argparse
import json
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402
from diskimpact.tolerance import choose  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--radius", type=int, default=20)
    parser.add_argument("--angle", type=float, default=45.0)
    parser.add_argument("--speed", type=float, default=0.1)
    parser.add_argument("--tolerance", default="1e-3")
    parser.add_argument("--out", type=Path, default=Path("results/bench/oblique_cost.json"))
    args = parser.parse_args()
    start = time.perf_counter()
    rows = []
    paper = Scene(model="A", impact_velocity=args.speed, angle=args.angle, radius=args.radius).dt
    for target in ("block", "wall"):
        fields = dict(model="A", impact_velocity=args.speed, angle=args.angle, radius=args.radius, target=target)
        choice = choose(Scene(**fields), args.tolerance)
        steps = [(paper, None), (4 * paper, None), (choice.settings.get("dt", paper), choice)]
        for dt, chosen in steps:
            scene = Scene(**fields | {"dt": dt})
            begin = time.perf_counter()
            result = scene.spec.run(scene)
            seconds = time.perf_counter() - begin
            points = result.settings["n_points"] + result.settings.get("target_sites", 0)
            rows.append({"target": target, "dt": dt, "seconds": seconds, "steps": result.steps, "cor": result.cor,
                         "points": points, "point_steps_per_second": points * result.steps / seconds,
                         "energy_drift_max": result.energy_drift_max,
                         "waves_returned": result.results.get("waves_returned"),
                         "tolerance": None if chosen is None else {"asked": args.tolerance, "note": chosen.note,
                                                                    "predicted_error": chosen.predicted_error,
                                                                    "base": chosen.base}})
            how = "" if chosen is None else f" (--tolerance {args.tolerance}: {chosen.note})"
            print(f"{target}, dt = {dt:g}: {seconds:.1f} s, {result.steps} steps, COR {result.cor:.8f}{how}", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"what": __doc__.split("\n\n")[0], "radius": args.radius, "angle": args.angle,
                                    "speed": args.speed, "rows": rows, "machine": platform.machine(),
                                    "commit": git_commit(), "versions": software_versions(),
                                    "date": time.strftime("%Y-%m-%d"), "seconds": time.perf_counter() - start},
                                   indent=1) + "\n")


if __name__ == "__main__":
    main()
