"""What one time step costs, per model: the numbers the command line's cost budget is made of.

    .venv/bin/python benchmarks/run_cost.py [--repeats 2] [--out results/bench/run_cost.json]

Each model runs small and medium scenes at T = 0; a run of S steps with W units of work per
step (points for a lattice, modes for model B, window sites x modes for model L's modal form:
Model.run_work) takes about S (a + b W) seconds of its run on one core. The fit (least squares
over the fastest of --repeats) gives a and b per model and form, and the peak memory of each
scene in its own process gives the memory per unit of work. diskimpact.models keeps half of
each fitted cost (a faster machine still meets its estimate) and the memory as measured.
"""

import argparse
import json
import os
from pathlib import Path
import platform
import subprocess
import sys

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import numpy as np  # noqa: E402

from diskimpact.record import git_commit, software_versions  # noqa: E402

# name: (model, form label, scene fields)
SCENES = {
    "A R4": ("A", "", dict(radius=4, impact_velocity=0.05)),
    "A R20": ("A", "", dict(radius=20, impact_velocity=0.2)),
    "A R30": ("A", "", dict(radius=30, impact_velocity=0.2)),
    "L R4": ("L", "verlet", dict(radius=4, impact_velocity=0.05)),
    "L R20": ("L", "verlet", dict(radius=20, impact_velocity=0.2)),
    "L R30": ("L", "verlet", dict(radius=30, impact_velocity=0.2)),
    "L modes R8": ("L", "modes", dict(radius=8, impact_velocity=0.1, form="modes")),
    "L modes R8 window 800": ("L", "modes", dict(radius=8, impact_velocity=0.1, form="modes", window=800)),
    "L modes R12": ("L", "modes", dict(radius=12, impact_velocity=0.1, form="modes")),
    "B 40": ("B", "", dict(modes=40, impact_velocity=0.05)),
    "B 437": ("B", "", dict(modes=437, impact_velocity=0.1)),
    "B 2000": ("B", "", dict(modes=2000, impact_velocity=0.2)),
}

CHILD = """
import json, resource, sys
from diskimpact.runner import run_impact
from diskimpact.scene import Scene
model, fields = json.loads(sys.argv[1])
scene = Scene(model=model, **fields)
count, unit = scene.spec.run_work(scene)
record = run_impact(scene)
print(json.dumps({"steps": record.steps, "seconds": record.wall_seconds, "work": count, "unit": unit,
                  "peak_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}))
"""


def measure(model, fields):
    """One run in a process of its own (its peak memory is its own): steps, seconds, work, memory."""
    done = subprocess.run([sys.executable, "-c", CHILD, json.dumps([model, fields])], check=True,
                          capture_output=True, text=True)
    return json.loads(done.stdout.splitlines()[-1])


def fit(rows):
    """(a, b) of seconds / steps = a + b work over `rows`, each coefficient at least 0."""
    work = np.array([row["work"] for row in rows], dtype=float)
    per_step = np.array([row["seconds"] / row["steps"] for row in rows])
    (a, b), *_ = np.linalg.lstsq(np.column_stack([np.ones_like(work), work]), per_step, rcond=None)
    if a < 0:
        a, b = 0.0, float(per_step @ work / (work @ work))
    if b < 0:
        a, b = float(per_step.mean()), 0.0
    return float(a), float(b)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("results/bench/run_cost.json"))
    args = parser.parse_args()
    rows = []
    for name, (model, form, fields) in SCENES.items():
        runs = [measure(model, fields) for _ in range(args.repeats)]
        best = min(runs, key=lambda run: run["seconds"])
        rows.append({"scene": name, "model": model, "form": form, **fields, **best,
                     "seconds_each": [run["seconds"] for run in runs],
                     "seconds_per_step": best["seconds"] / best["steps"]})
        print(f"{name}: {best['steps']} steps x {best['work']} {best['unit']}: {best['seconds']:.2f} s, "
              f"{best['peak_bytes'] / 1e6:.0f} MB", file=sys.stderr)
    fits = {}
    for key in sorted({(row["model"], row["form"]) for row in rows}):
        group = [row for row in rows if (row["model"], row["form"]) == key]
        a, b = fit(group)
        peaks = np.array([row["peak_bytes"] for row in group], dtype=float)
        work = np.array([row["work"] for row in group], dtype=float)
        slope = float(np.polyfit(work, peaks, 1)[0]) if len(set(work)) > 1 else 0.0
        fits[" ".join(filter(None, key))] = {
            "step_seconds": a, "work_seconds": b, "unit": group[0]["unit"],
            "memory_per_work_bytes": max(slope, 0.0), "memory_base_bytes": float(peaks.min()),
            "worst_fit_ratio": max(row["seconds_per_step"] / (a + b * row["work"]) for row in group)}
    report = {"what": __doc__.split("\n\n")[2].replace("\n", " "), "rows": rows, "fits": fits,
              "repeats": args.repeats, "machine": platform.processor() or platform.machine(),
              "cores": os.cpu_count(), "commit": git_commit(), "versions": software_versions()}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(fits, indent=2))


if __name__ == "__main__":
    main()
