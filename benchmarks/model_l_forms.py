"""Model L's two forms side by side: normal modes (exact free flow, wall kicks on a contact
window) against velocity Verlet in real space, per impact.

    .venv/bin/python benchmarks/model_l_forms.py [--radii 10 15 20] [--out results/bench/model_l_forms.json]

At v = 0.1c and dt = 3.2e-3 (model L's figure-1 step) for each radius: the COR of each form,
their difference, the wall seconds of each (one run each, in-process, after a warm-up that
pays for imports), and the time of the dense eigendecomposition the modal form starts with.
"""

import argparse
import json
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import numpy as np  # noqa: E402

from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.network.lattice import build_disk  # noqa: E402
from diskimpact.linear.normal_modes import normal_modes  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402


def timed(scene):
    started = time.perf_counter()
    record = run_impact(scene)
    return time.perf_counter() - started, record


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--radii", type=int, nargs="+", default=[10, 15, 20])
    parser.add_argument("--velocity", type=float, default=0.1)
    parser.add_argument("--dt", type=float, default=3.2e-3)
    parser.add_argument("--out", type=Path, default=Path("results/bench/model_l_forms.json"))
    args = parser.parse_args()
    run_impact(Scene("L", args.velocity, radius=5, dt=args.dt, form="modes"))   # warm-up
    rows = []
    for radius in args.radii:
        disk = build_disk(radius)
        started = time.perf_counter()
        normal_modes(disk.positions, disk.bonds)
        eigen_seconds = time.perf_counter() - started
        modes_seconds, modes = timed(Scene("L", args.velocity, radius=radius, dt=args.dt, form="modes"))
        verlet_seconds, verlet = timed(Scene("L", args.velocity, radius=radius, dt=args.dt))
        rows.append({"radius": radius, "sites": disk.n_points, "modes": int(modes.settings["modes"]),
                     "window_sites": int(modes.settings["wall_sites"]),
                     "cor_modes": modes.cor, "cor_verlet": verlet.cor, "cor_difference": modes.cor - verlet.cor,
                     "seconds_modes": modes_seconds, "seconds_verlet": verlet_seconds,
                     "seconds_eigendecomposition": eigen_seconds, "steps": verlet.steps})
        print(f"R = {radius}: COR modes {modes.cor:.10f}, Verlet {verlet.cor:.10f} (diff {modes.cor - verlet.cor:.1e}); "
              f"{modes_seconds:.2f} s (of which eigh {eigen_seconds:.2f} s) against {verlet_seconds:.2f} s")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "benchmark": "model L, normal modes against real-space velocity Verlet",
        "velocity": args.velocity, "dt": args.dt, "rows": rows,
        "machine": {"python": platform.python_version(), "processor": platform.processor() or platform.machine(),
                    "cores": os.cpu_count()},
        "commit": git_commit(), "versions": software_versions(),
        "largest_cor_difference": float(np.max(np.abs([r["cor_difference"] for r in rows]))),
    }, indent=1) + "\n")


if __name__ == "__main__":
    main()
