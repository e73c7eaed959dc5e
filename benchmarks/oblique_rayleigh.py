"""Does the softer block's e turn up where the disk slides at the block's Rayleigh speed, at
another normal speed too? (issue 22; figure 12 has v_n = 0.05c), one run.

    .venv/bin/python benchmarks/oblique_rayleigh.py [--normal 0.1] [--jobs 2]
                                                    [--out results/bench/oblique_rayleigh.json]

Model A, R = 4, dt = 6.4e-3, T = 0, on figure 12's softer block (45R x 12R, k_w/k_d = 0.5) at a
fixed normal speed: e and the excess over the head-on e against the sliding speed v_t over the
block's Rayleigh speed (0.9194 c_t, c_t = sqrt(3/8) sqrt(k_w/k_d) c for the triangular lattice,
sigma = 1/3: the root of the Rayleigh equation at c_l^2 / c_t^2 = 3). One run per core.
"""

import argparse
from concurrent.futures import ProcessPoolExecutor
import json
import math
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

TANGENTS = (0.0, 2.0, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0)
STIFFNESS = 0.5
RAYLEIGH_OVER_SHEAR = 0.9194016867619660   # sqrt of the Rayleigh equation's root at (c_l/c_t)^2 = 3


def rayleigh_speed(stiffness=STIFFNESS):
    """c: the triangular block's Rayleigh wave speed at k_w/k_d = stiffness."""
    return RAYLEIGH_OVER_SHEAR * math.sqrt(3.0 / 8.0) * math.sqrt(stiffness)


def one(job):
    normal, tangent = job
    angle = math.degrees(math.atan(tangent))
    scene = Scene(model="A", radius=4, dt=6.4e-3, target="block", target_width=45.0, target_thickness=12.0,
                  target_stiffness=STIFFNESS, angle=angle, impact_velocity=normal / math.cos(math.radians(angle)))
    begin = time.perf_counter()
    result = scene.spec.run(scene)
    return {"tan_angle": tangent, "tangential_velocity": scene.tangential_velocity, "cor": result.cor,
            "tangential_cor": result.results.get("tangential_cor", -1.0), "spin": result.results.get("spin", 0.0),
            "surface_tilt_at_peak_force": result.results["surface_tilt_at_peak_force"],
            "target_energy_after": result.results["target_energy_after"],
            "energy_drift_max": result.energy_drift_max, "seconds": time.perf_counter() - begin}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--normal", type=float, default=0.1)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("results/bench/oblique_rayleigh.json"))
    args = parser.parse_args()
    start = time.perf_counter()
    with ProcessPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(one, [(args.normal, t) for t in TANGENTS]))
    head_on = rows[0]["cor"]
    speed = rayleigh_speed()
    for row in rows:
        row |= {"excess": row["cor"] - head_on, "over_rayleigh": row["tangential_velocity"] / speed}
        print(f"tan {row['tan_angle']:g}: v_t = {row['tangential_velocity']:.3f} c ({row['over_rayleigh']:.2f} c_R), "
              f"e = {row['cor']:.5f}, excess {row['excess']:+.5f}", flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"what": __doc__.split("\n\n")[0], "normal_velocity": args.normal,
                                    "target_stiffness": STIFFNESS, "rayleigh_speed": speed, "rows": rows,
                                    "machine": platform.machine(), "commit": git_commit(),
                                    "versions": software_versions(), "date": time.strftime("%Y-%m-%d"),
                                    "seconds": time.perf_counter() - start}, indent=1) + "\n")


if __name__ == "__main__":
    main()
