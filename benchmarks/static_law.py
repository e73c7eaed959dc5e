"""Model A's static contact law per disk: LAMMPS minimize from rest against Newton's start.

    .venv/bin/python benchmarks/static_law.py [--radii 40 80] [--loads 1e-4 1e-2 9] [--out results/bench/static_law.json]

For each radius, the paper's loads F/(Y R) pressed in order (diskimpact.network.pressing) twice
in-process: with the deck's own start (the disk at rest, `start="rest"`, what the committed
results/static/A_R*.csv were made with) and with Newton's steps first (the default). Per load:
the wall seconds (the first load of each pays for writing the disk, and Newton's first for
factoring the stiffness), the iterations (Newton's steps plus minimize's) and h of each, and
their relative difference.
"""

import argparse
from functools import partial
import json
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.model_a.minimize import press_disk  # noqa: E402
from diskimpact.network.network_model import site_count  # noqa: E402
from diskimpact.network.pressing import pressings  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.static_law import log_spaced  # noqa: E402

STARTS = ("rest", "newton")


def timed_law(settings, loads, start):
    """[(seconds, iterations, h/R)] per load of model A's static law from `start`."""
    pressed = pressings(partial(press_disk, start=start), settings, loads)
    rows = []
    for _ in loads:
        began = time.perf_counter()
        row = next(pressed)
        rows.append((time.perf_counter() - began, row["iterations"], row["compression"]))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--radii", type=int, nargs="+", default=[40, 80])
    parser.add_argument("--loads", type=float, nargs=3, metavar=("FIRST", "LAST", "COUNT"), default=(1e-4, 1e-2, 9))
    parser.add_argument("--out", type=Path, default=Path("results/bench/static_law.json"))
    args = parser.parse_args()
    loads = log_spaced(*args.loads)
    rows, totals = [], []
    for radius in args.radii:
        settings = {"radius": radius, "lattice_angle": 0.0, "wall_decay": 100.0}
        laws = {start: timed_law(settings, loads, start) for start in STARTS}
        for load, rest, newton in zip(loads, laws["rest"], laws["newton"]):
            rows.append({"radius": radius, "load": load,
                         "seconds_rest": rest[0], "seconds_newton": newton[0],
                         "iterations_rest": rest[1], "iterations_newton": newton[1],
                         "compression_rest": rest[2], "compression_newton": newton[2],
                         "compression_difference": newton[2] / rest[2] - 1.0})
        total = {start: sum(seconds for seconds, _, _ in laws[start]) for start in STARTS}
        totals.append({"radius": radius, "sites": site_count(radius), "loads": len(loads),
                       "seconds_rest": total["rest"], "seconds_newton": total["newton"],
                       "speedup": total["rest"] / total["newton"]})
        print(f"R = {radius}: {len(loads)} loads in {total['newton']:.1f} s against {total['rest']:.1f} s from rest; "
              f"iterations {min(n[1] for n in laws['newton'])}-{max(n[1] for n in laws['newton'])} against "
              f"{min(r[1] for r in laws['rest'])}-{max(r[1] for r in laws['rest'])}; h apart by at most "
              f"{max(abs(row['compression_difference']) for row in rows if row['radius'] == radius):.1e}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "benchmark": "model A's static contact law: LAMMPS minimize from rest against Newton's start",
        "loads": loads, "totals": totals, "rows": rows,
        "largest_compression_difference": max(abs(row["compression_difference"]) for row in rows),
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(),
                    "cores": os.cpu_count()},
        "commit": git_commit(), "versions": software_versions(),
    }, indent=1) + "\n")


if __name__ == "__main__":
    main()
