"""The thermal start without the empty flight against the old start: same physics, less cost.

    .venv/bin/python benchmarks/thermal_start.py [--samples 20] [--jobs 2] [--out results/bench/thermal_start.json]

The new start (diskimpact.network.start_gap) runs the Maxwellian disk free for 10 sqrt(m/kappa)
and places it where its deepest dip just touches the wall's reach; the old one put the sites at
rest 3 sqrt(T) d0 above the reach and ended once the centre of mass was back at its start height
(start_gap.FREE_RUN_TIME = 0 runs it). Model A runs both, with the same seeds:

- on an R = 8 disk at every (v, T) of the paper's temperature sweep (17 velocities, 5
  temperatures), --samples seeds each, at dt = 6.4e-3 (both starts at the same step);
- at four points of the paper profile (R = 20, dt = 3.2e-3, its T > 0 step), --paper-samples seeds.

Per point: both sample means and standard errors, their difference in combined standard errors
(|z| <= 2 is the bar), the two-sample Kolmogorov-Smirnov p-value, and the mean steps and core
seconds per sample of each start. The equipartition measurement (kinetic temperature against
time on the free R = 20 disk) goes in the same file.
"""

import argparse
import json
from multiprocessing import Pool
import os
from pathlib import Path
import platform
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

from diskimpact.network import start_gap  # noqa: E402
from diskimpact.record import git_commit, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

TEMPERATURES = (0.01, 0.02, 0.03, 0.04, 0.05)
VELOCITIES = (0.002, 0.005, 0.01, 0.03, 0.045, 0.06, 0.075, 0.09, 0.105, 0.12, 0.14, 0.16, 0.18, 0.2,
              0.225, 0.25, 0.3)
PAPER_POINTS = ((0.03, 0.002), (0.03, 0.03), (0.03, 0.2), (0.05, 0.1))
SMALL = {"radius": 8, "dt": 6.4e-3}
PAPER = {"radius": 20, "dt": 3.2e-3}


def one_sample(task):
    """(start, T, v, seed, cor or None, steps, seconds, error, radius) of one model A impact;
    start 'old' or 'new'."""
    start, fields, temperature, velocity, seed = task
    start_gap.FREE_RUN_TIME = 0.0 if start == "old" else FREE_TIME
    scene = Scene(model="A", temperature=temperature, impact_velocity=velocity, seed=seed, **fields)
    began = time.perf_counter()
    try:
        result = scene.spec.run(scene)
    except Exception as error:  # an unstable or unfinished sample: counted, never averaged
        return (start, temperature, velocity, seed, None, 0, time.perf_counter() - began, type(error).__name__,
                fields["radius"])
    return start, temperature, velocity, seed, result.cor, result.steps, time.perf_counter() - began, "", fields["radius"]


FREE_TIME = start_gap.FREE_RUN_TIME


def compare(samples):
    """The statistics of one point from its samples [(start, ..., cor, steps, seconds, error)]."""
    row = {}
    for start in ("old", "new"):
        mine = [s for s in samples if s[0] == start]
        cors = np.array([s[4] for s in mine if s[4] is not None])
        row[start] = {"n": int(cors.size), "failed": sum(1 for s in mine if s[4] is None),
                      "mean": float(cors.mean()), "se": float(cors.std(ddof=1) / np.sqrt(cors.size)),
                      "std": float(cors.std(ddof=1)),
                      "steps": float(np.mean([s[5] for s in mine if s[4] is not None])),
                      "seconds": float(np.mean([s[6] for s in mine]))}
    old, new = row["old"], row["new"]
    combined = float(np.hypot(old["se"], new["se"]))
    cors = {start: [s[4] for s in samples if s[0] == start and s[4] is not None] for start in ("old", "new")}
    row["difference"] = new["mean"] - old["mean"]
    row["z"] = row["difference"] / combined if combined > 0 else 0.0
    row["ks_p"] = float(stats.ks_2samp(cors["old"], cors["new"]).pvalue)
    row["cost_ratio"] = old["seconds"] / new["seconds"]
    return row


def equipartition(radius=20, temperatures=(0.03,), seeds=(1, 2, 3, 4), horizon=50.0):
    """Kinetic temperature / T of the free disk (model L's linear springs, model A's protocol: the
    Maxwellian at the rest sites) averaged over seeds, at times 0.5 ... horizon sqrt(m/kappa). Linear
    springs scale with T, so one temperature says it for all; model A's LAMMPS run agrees (0.50 from
    5 sqrt(m/kappa) on at T/T0 = 0.01, 0.03, 0.05)."""
    from diskimpact.linear.dynamics import thermal_velocities
    from diskimpact.linear.stiffness import stiffness_matrix
    from diskimpact.network.lattice import build_disk

    disk = build_disk(radius)
    stiffness = stiffness_matrix(disk.positions, disk.bonds)
    dt, n = 3.2e-3, disk.n_points
    times = np.arange(1, int(horizon / dt) + 1) * dt
    out = {}
    for temperature in temperatures:
        curves = []
        for seed in seeds:
            x, v = disk.positions.copy(), thermal_velocities(disk.positions, temperature, seed)
            force = -(stiffness @ (x - disk.positions).ravel()).reshape(n, 2)
            kinetic = []
            for _ in times:
                v += 0.5 * dt * force
                x += dt * v
                force = -(stiffness @ (x - disk.positions).ravel()).reshape(n, 2)
                v += 0.5 * dt * force
                kinetic.append(float(np.sum(v ** 2)) / (2 * n - 2) / temperature)
            curves.append(kinetic)
        mean = np.mean(curves, axis=0)
        out[str(temperature)] = {f"{t:g}": float(mean[np.searchsorted(times, t)]) for t in (0.5, 1, 2, 3, 5, 10, 20, 50)
                                 if t <= horizon}
        late = mean[times >= 5.0]
        out[str(temperature)]["settled_from_5"] = {"mean": float(late.mean()), "min": float(late.min()),
                                                   "max": float(late.max())}
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=20, help="seeds per (v, T) on the R = 8 disk")
    parser.add_argument("--paper-samples", type=int, default=10, help="seeds per point at R = 20")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--temperatures", type=float, nargs="+", default=TEMPERATURES, help="R = 8: these T/T0")
    parser.add_argument("--velocities", type=float, nargs="+", default=VELOCITIES, help="R = 8: these v/c")
    parser.add_argument("--paper-points", type=float, nargs="*", default=[x for p in PAPER_POINTS for x in p],
                        metavar="T V", help="R = 20: these (T, v) pairs")
    parser.add_argument("--out", default="results/bench/thermal_start.json")
    args = parser.parse_args(argv)
    paper_points = list(zip(args.paper_points[::2], args.paper_points[1::2]))
    tasks = [(start, SMALL, t, v, seed) for t in args.temperatures for v in args.velocities
             for seed in range(1, args.samples + 1) for start in ("old", "new")]
    tasks += [(start, PAPER, t, v, seed) for t, v in paper_points
              for seed in range(1, args.paper_samples + 1) for start in ("old", "new")]
    began = time.perf_counter()
    done = []
    with Pool(args.jobs) as pool:
        for k, sample in enumerate(pool.imap_unordered(one_sample, tasks, chunksize=4), 1):
            done.append(sample)
            if k % 200 == 0 or k == len(tasks):
                print(f"thermal_start: {k} of {len(tasks)} samples, {time.perf_counter() - began:.0f} s",
                      flush=True)
    by_point = {}
    for sample in done:
        by_point.setdefault((sample[8], sample[1], sample[2]), []).append(sample)
    rows = [{"radius": radius, "dt": (SMALL if radius == 8 else PAPER)["dt"], "temperature": t,
             "impact_velocity": v, **compare(samples)} for (radius, t, v), samples in sorted(by_point.items())]
    small = [r for r in rows if r["radius"] == 8]
    summary = {
        "points": len(small),
        "within_2_se": sum(abs(r["z"]) <= 2 for r in small),
        "ks_below_0.05": sum(r["ks_p"] < 0.05 for r in small),
        "ks_below_0.01": sum(r["ks_p"] < 0.01 for r in small),
        "largest_abs_z": max((abs(r["z"]) for r in small), default=None),
        "expected_ks_below_0.05_by_chance": 0.05 * len(small),
    }
    report = {
        "what": __doc__.split("\n\n")[2].replace("\n", " "),
        "free_run_time": FREE_TIME,
        "equipartition": equipartition(),
        "summary_R8": summary,
        "rows": rows,
        "seconds": time.perf_counter() - began,
        "jobs": args.jobs,
        "machine": platform.platform(),
        "commit": git_commit(),
        "versions": software_versions(),
        "date": time.strftime("%Y-%m-%d"),
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


if __name__ == "__main__":
    main()
