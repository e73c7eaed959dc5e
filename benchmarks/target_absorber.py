"""Can a damped zone make the published 8R x 2R block behave as a half-space? (issue 22), one run.

    .venv/bin/python benchmarks/target_absorber.py [--radius 4] [--speed 0.1]
                                                   [--out results/bench/target_absorber.json]

Model A, T = 0, head-on at `speed`, k_w = k_d, at 4 times the paper's step. The reference is the
large block (45R x 12R), on which no reflected wave comes back under the disk before the contact
ends; against it the 8R x 2R block bare and with an absorber (`target_absorber` R wide inside its
held sides and bottom, damping time `target_absorber_time`), each run's e, the energy the block
and the absorber keep, whether a wave came back, and its wall seconds. One core.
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

WIDTHS = (0.25, 0.5, 1.0)          # R: the absorber's width (the block under the contact keeps 2R - width)
TIMES = (1.0, 10.0, 100.0)         # sqrt(m / kappa): its damping time


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--radius", type=int, default=4)
    parser.add_argument("--speed", type=float, default=0.1)
    parser.add_argument("--out", type=Path, default=Path("results/bench/target_absorber.json"))
    args = parser.parse_args()
    start = time.perf_counter()
    base = dict(model="A", impact_velocity=args.speed, radius=args.radius, dt=6.4e-3, target="block")
    cases = [("large block", {"target_width": 45.0, "target_thickness": 12.0}), ("8R x 2R, bare", {})]
    cases += [(f"8R x 2R, absorber {w:g} R, time {t:g}", {"target_absorber": w, "target_absorber_time": t})
              for w in WIDTHS for t in TIMES]
    rows = []
    for name, fields in cases:
        scene = Scene(**base | fields)
        begin = time.perf_counter()
        result = scene.spec.run(scene)
        seconds = time.perf_counter() - begin
        results = result.results
        rows.append({"case": name, **fields, "cor": result.cor, "contact_time": result.contact_time,
                     "target_energy_after": results["target_energy_after"],
                     "absorbed_energy_after": results["absorbed_energy_after"],
                     "waves_returned": results["waves_returned"], "energy_balance": results["energy_balance"],
                     "seconds": seconds})
        print(f"{name}: e = {result.cor:.5f}, block {results['target_energy_after']:.4f}, absorbed "
              f"{results['absorbed_energy_after']:.4f}, {seconds:.1f} s", flush=True)
    reference = rows[0]["cor"]
    for row in rows:
        row["cor_minus_large_block"] = row["cor"] - reference
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"what": __doc__.split("\n\n")[0], "radius": args.radius, "speed": args.speed,
                                    "rows": rows, "machine": platform.machine(), "commit": git_commit(),
                                    "versions": software_versions(), "date": time.strftime("%Y-%m-%d"),
                                    "seconds": time.perf_counter() - start}, indent=1) + "\n")


if __name__ == "__main__":
    main()
