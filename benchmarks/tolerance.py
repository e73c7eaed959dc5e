"""--tolerance against the paper's settings, side by side in one run: speed-up and COR difference.

    .venv/bin/python benchmarks/tolerance.py [--repeats 3] [--out results/bench/tolerance.json]

For model A (R = 20) at 0.01c, 0.1c and 0.2c and model B (437 modes) at 0.1c: one impact at
the paper's settings and one at the settings `--tolerance 1e-3` chooses from the committed
calibration table, each timed in-process (best of --repeats, after one warm-up run that pays
for imports and mode tables), plus the reference impact (model A, R = 20, 0.1c, paper dt)
that says how fast this machine ran in this sitting.
"""

import argparse
import json
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact import tolerance  # noqa: E402
from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

CASES = [({"model": "A", "radius": 20}, v) for v in (0.01, 0.1, 0.2)] + [({"model": "B", "modes": 437}, 0.1)]


def best_of(scene, repeats, choice=None):
    chosen = None if choice is None else choice.to_dict()
    run_impact(scene, tolerance=chosen)  # warm-up: imports, disk files, mode tables
    records = []
    for _ in range(repeats):
        started = time.perf_counter()
        record = run_impact(scene, tolerance=chosen)
        records.append((time.perf_counter() - started, record))
    seconds, record = min(records, key=lambda pair: pair[0])
    return seconds, record


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--tolerance", default="1e-3")
    parser.add_argument("--out", type=Path, default=Path("results/bench/tolerance.json"))
    args = parser.parse_args()
    rows = []
    for fields, velocity in CASES:
        paper = Scene(**fields, impact_velocity=velocity)
        tuned, choice = tolerance.apply(paper, args.tolerance)
        paper_seconds, paper_record = best_of(paper, args.repeats)
        tuned_seconds, tuned_record = best_of(tuned, args.repeats, choice)
        rows.append({"model": paper.model, "scene": fields, "impact_velocity": velocity,
                     "tolerance": args.tolerance, "chosen": choice.settings, "fallback": choice.fallback,
                     "predicted_error": choice.predicted_error, "paper_seconds": paper_seconds,
                     "tuned_seconds": tuned_seconds, "speedup": paper_seconds / tuned_seconds,
                     "paper_cor": paper_record.cor, "tuned_cor": tuned_record.cor,
                     "cor_difference": abs(tuned_record.cor - paper_record.cor),
                     "within_tolerance": abs(tuned_record.cor - paper_record.cor) <= float(args.tolerance)})
        print(f"{paper.model} v = {velocity:g}: paper {paper_seconds:.3f} s, {choice.settings} "
              f"{tuned_seconds:.3f} s: x{rows[-1]['speedup']:.1f}, |dCOR| = {rows[-1]['cor_difference']:.2g}",
              flush=True)
    reference = next(r for r in rows if r["model"] == "A" and r["impact_velocity"] == 0.1)["paper_seconds"]
    report = {"cases": rows, "reference_impact_seconds": reference,
              "reference_impact": "model A, R = 20, 0.1c, paper dt (in-process, best of repeats)",
              "repeats": args.repeats, "machine": platform.node(), "cpu_count": os.cpu_count(),
              "versions": software_versions(), "commit": git_commit(), "calibration_sha256": choice.table_sha256}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
