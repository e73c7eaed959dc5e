"""How smooth a lattice target's surface is to a disk site (issue 22): the design of the
disk-target interaction V0 exp(-a r) between every disk site and every target site.

    .venv/bin/python benchmarks/target_surface.py [--out results/bench/target_surface.json]

The flat wall acts on a site's height alone; a lattice target is a sum of exponentials from its
surface sites, corrugated with the lattice's period d0. For the top of a triangular lattice
(rows at y = -k sqrt(3)/2, each shifted by d0/2, one row along the surface) and each decay rate a,
this finds, across one period of x, the height y*(x) where the summed potential pushes a site up
with a given force f, and reports

    corrugation      max - min of y*(x) over the period, d0 (0: a flat wall)
    slope            the largest |F_x / F_y| at y*(x): the tangential push a sliding site feels,
                     a friction coefficient that the lattice's surface makes by itself
    height           the mean y*, d0

at the per-site forces a contact sees: f from 1e-4 to 1e-1 kappa (the start's and a hard impact's).
V0 = a / 2 (the flat wall's rule); every target site within ln(a V0 / f) / a + 14 / a + 1 d0 counts
(a cutoff nearer the height corrugates the sum by itself: e^-14 of the push at its edge). No model
runs here; this is the measurement the interaction's defaults come from.
"""

import argparse
import json
import math
from pathlib import Path
import time

import numpy as np

DECAYS = (1.0, 2.0, 3.0, 3.5, 4.0, 5.0, 7.0, 10.0, 20.0, 100.0)   # a, 1/d0 (100: the flat wall's)
FORCES = (1e-4, 1e-3, 1e-2, 1e-1)                            # kappa d0 on one site
ROW = math.sqrt(3.0) / 2.0


def surface_sites(cutoff):
    """Sites (M, 2) of a triangular half-space below y = 0 within `cutoff` of the surface, and
    within cutoff + 2 d0 of x = 0 (all a site above 0 <= x <= 1 can reach)."""
    rows = int(math.ceil(cutoff / ROW)) + 1
    width = int(math.ceil(cutoff)) + 2
    sites = [(i + 0.5 * (k % 2), -k * ROW) for k in range(rows) for i in range(-width, width + 1)]
    return np.array(sites)


def push(point, sites, decay, strength, cutoff):
    """(F_x, F_y) on a site at `point` from every target site within `cutoff` (V0 exp(-a r))."""
    d = point - sites
    r = np.hypot(d[:, 0], d[:, 1])
    near = r < cutoff
    magnitude = decay * strength * np.exp(-decay * r[near])
    return (magnitude[:, None] * d[near] / r[near, None]).sum(axis=0)


def height_at(x, force, sites, decay, strength, cutoff):
    """y* where F_y = force above x (bisection on the monotone push), and F_x / F_y there."""
    low, high = 1e-3, cutoff
    for _ in range(80):
        middle = 0.5 * (low + high)
        if push(np.array([x, middle]), sites, decay, strength, cutoff)[1] > force:
            low = middle
        else:
            high = middle
    fx, fy = push(np.array([x, 0.5 * (low + high)]), sites, decay, strength, cutoff)
    return 0.5 * (low + high), fx / fy


def measure(decay, force, points=41):
    strength = 0.5 * decay
    # the cutoff reaches 14 / a beyond the height where one site alone pushes with f: a target
    # site at the cutoff adds e^-14 of the push, so cutting the sum there does not corrugate it
    cutoff = (math.log(decay * strength / force) + 14.0) / decay + 1.0
    sites = surface_sites(cutoff)
    heights, slopes = zip(*(height_at(x, force, sites, decay, strength, cutoff) for x in np.linspace(0.0, 1.0, points)))
    return {"decay": decay, "force": force, "cutoff": cutoff, "height": float(np.mean(heights)),
            "corrugation": float(np.ptp(heights)), "slope": float(np.max(np.abs(slopes)))}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", type=Path, default=Path("results/bench/target_surface.json"))
    args = parser.parse_args()
    start = time.perf_counter()
    rows = [measure(a, f) for a in DECAYS for f in FORCES]
    for row in rows:
        print(f"a = {row['decay']:5g}/d0, f = {row['force']:.0e}: height {row['height']:.3f} d0, corrugation "
              f"{row['corrugation']:.2e} d0, largest |F_x/F_y| {row['slope']:.2e}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"what": __doc__.split("\n\n")[1].replace("\n", " "), "rows": rows,
                                    "date": time.strftime("%Y-%m-%d"), "seconds": time.perf_counter() - start},
                                   indent=1) + "\n")


if __name__ == "__main__":
    main()
