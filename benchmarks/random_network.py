"""The random isotropic network (diskimpact.network.random_network): what it is before it is impacted.

    .venv/bin/python benchmarks/random_network.py [--sizes 40 80 160] [--seeds 5] [--radii 20 40 80]
                                                  [--out results/bench/random_network.json]

Per periodic box size L (the sample of a disk of radius R = L/2) and network seed: the elastic
constants by homogeneous strain (diskimpact.network.elastic), relaxed and affine, Y, sigma,
c_l, c_t and the bar speed c = sqrt(Y/rho) in the triangular lattice's units (m = kappa = d0 = 1),
with their mean and spread over seeds. Per disk radius and seed: the points against the
triangular disk's (its mass), the bonds, the longest bond and the smallest triangle angle, and
the seconds to build it.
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

from diskimpact.network import elastic, random_network  # noqa: E402
from diskimpact.network.lattice import build_disk  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402

QUANTITIES = ("youngs_modulus", "poisson_ratio", "longitudinal_speed", "transverse_speed", "bar_speed",
              "density", "anisotropy")


def spread(rows, key):
    values = np.array([row[key] for row in rows])
    return {"mean": float(values.mean()), "std": float(values.std(ddof=1)) if len(values) > 1 else 0.0,
            "min": float(values.min()), "max": float(values.max())}


def constants(sizes, seeds):
    out = []
    for size in sizes:
        rows = []
        for seed in seeds:
            began = time.perf_counter()
            sample = elastic.random_periodic_sample(size, seed)
            built = time.perf_counter() - began
            relaxed = elastic.elastic_constants(sample).to_dict()
            affine = elastic.elastic_constants(sample, relax=False).to_dict()
            rows.append({"seed": seed, "points": len(sample.positions), "bonds": len(sample.bonds),
                         "seconds": time.perf_counter() - began, "build_seconds": built,
                         "relaxed": relaxed, "affine": affine})
            print(f"L = {size}, seed {seed}: Y = {relaxed['youngs_modulus']:.4f} (affine {affine['youngs_modulus']:.4f}), "
                  f"sigma = {relaxed['poisson_ratio']:.4f}, c = {relaxed['bar_speed']:.4f}", flush=True)
        out.append({"size": size, "samples": rows,
                    "relaxed": {q: spread([r["relaxed"] for r in rows], q) for q in QUANTITIES},
                    "affine": {q: spread([r["affine"] for r in rows], q) for q in QUANTITIES}})
    return out


def disks(radii, seeds):
    out = []
    for radius in radii:
        lattice = build_disk(radius).n_points
        rows = []
        for seed in seeds:
            began = time.perf_counter()
            disk = random_network.build_random_disk(radius, seed)
            seconds = time.perf_counter() - began
            rows.append({"seed": seed, "points": len(disk.positions), "mass_ratio": len(disk.positions) / lattice,
                         "bonds": len(disk.bonds), "longest_bond": float(disk.rest_lengths.max()),
                         "smallest_angle_degrees": float(random_network.smallest_angles(disk.positions, disk.bonds).min()),
                         "seconds": seconds})
        out.append({"radius": radius, "lattice_points": lattice, "disks": rows,
                    "mass_ratio": spread(rows, "mass_ratio"), "seconds": spread(rows, "seconds")})
        print(f"R = {radius}: mass ratio {out[-1]['mass_ratio']['mean']:.4f} +- {out[-1]['mass_ratio']['std']:.4f}",
              flush=True)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[40, 80, 160])
    parser.add_argument("--radii", type=int, nargs="+", default=[20, 40, 80])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--out", type=Path, default=Path("results/bench/random_network.json"))
    args = parser.parse_args()
    seeds = list(range(1, args.seeds + 1))
    began = time.perf_counter()
    result = {"what": __doc__.splitlines()[0], "units": "m = kappa = d0 = 1 (the triangular lattice's: Y = 2/sqrt(3), "
              "sigma = 1/3, c = 1)", "min_spacing": random_network.MIN_SPACING,
              "rim_spacing": random_network.RIM_SPACING, "seeds": seeds,
              "constants": constants(args.sizes, seeds), "disks": disks(args.radii, seeds),
              "machine": platform.processor() or platform.machine(), "commit": git_commit(),
              "versions": software_versions(), "date": time.strftime("%Y-%m-%d")}
    result["seconds"] = time.perf_counter() - began
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"wrote {args.out} ({result['seconds']:.0f} s)")


if __name__ == "__main__":
    main()
