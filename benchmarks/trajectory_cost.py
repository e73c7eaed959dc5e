"""What a trajectory costs: one impact with and without --trajectory, per model, written to disk
as the command line writes it (record, series, final configuration, and the dump).

    .venv/bin/python benchmarks/trajectory_cost.py [--repeats 3] [--out results/bench/trajectory_cost.json]

Scenes: v = 0.1 c, T = 0 at each model's paper settings: model A and model L at R = 20 d0
(1459 sites, dt 1.6e-3), model B with 437 modes (dt 1.25e-3, its dump on a polar grid). Each
case runs `repeats` times, alternating off and on so that a drifting machine load hits both
alike; the table keeps the median wall seconds, the throughput (site-steps or mode-steps per
second) and the dump's size. Off means no trajectory at all: the model runs exactly as it does
in every workflow job.

With --deck-before REV it also runs the model A deck as a person does (`lmp -in`, v = 0.1 c,
R = 20, no trajectory) against the deck of git revision REV (before trajectories existed),
alternating, and keeps the fastest and the median of each: the cost of the trajectory lines
in a deck that writes none.
"""

import argparse
import json
import os
from pathlib import Path
import platform
import statistics
import subprocess
import sys
import tempfile
import time

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

from diskimpact.runner import run_impact  # noqa: E402
from diskimpact.models import get  # noqa: E402
from diskimpact.record import git_commit, output_paths, software_versions  # noqa: E402
from diskimpact.scene import Scene  # noqa: E402

SCENES = {
    "A R20": dict(model="A", impact_velocity=0.1, radius=20),
    "L R20": dict(model="L", impact_velocity=0.1, radius=20),
    "B 437": dict(model="B", impact_velocity=0.1, modes=437),
}


def timed(scene, folder, every):
    """(wall seconds, record, dump bytes) of one run written into `folder`."""
    out = Path(folder) / "run.json"
    started = time.perf_counter()
    record = run_impact(scene, out, trajectory=every)
    seconds = time.perf_counter() - started
    dump = output_paths(out, trajectory=True)["trajectory"]
    size = dump.stat().st_size if every is not None else 0
    for path in Path(folder).iterdir():
        path.unlink()
    return seconds, record, size


DECK = Path("lammps_inputs/impact_A.lmp")


def deck_seconds(deck, folder):
    """Wall seconds of one plain `lmp -in deck -var v 0.1` run, its outputs in `folder`."""
    lmp = Path(sys.prefix) / "bin" / "lmp"
    started = time.perf_counter()
    subprocess.run([str(lmp), "-in", str(deck), "-var", "v", "0.1", "-var", "out", str(Path(folder) / "deck"),
                    "-log", "none", "-screen", "none"], check=True)
    return time.perf_counter() - started


def deck_comparison(revision, repeats):
    """{deck: {fastest, median, seconds}} of the deck now and at `revision`, run alternately."""
    with tempfile.TemporaryDirectory(prefix="diskimpact-bench-") as folder:
        before = Path(folder) / "impact_A_before.lmp"
        before.write_text(subprocess.run(["git", "show", f"{revision}:{DECK}"], check=True, capture_output=True,
                                         text=True).stdout)
        seconds = {"now": [], revision: []}
        for _ in range(repeats):
            seconds["now"].append(deck_seconds(DECK, folder))
            seconds[revision].append(deck_seconds(before, folder))
    for name, times in seconds.items():
        print(f"deck {name}, no trajectory: fastest {min(times):.2f} s, median {statistics.median(times):.2f} s")
    return {name: {"fastest": min(times), "median": statistics.median(times), "seconds": times}
            for name, times in seconds.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--every", type=int, nargs="+", default=[200, 1000])
    parser.add_argument("--models", nargs="+", default=list(SCENES))
    parser.add_argument("--deck-before", default=None, metavar="REV",
                        help="also time the deck without a trajectory against its version at git revision REV")
    parser.add_argument("--deck-repeats", type=int, default=6)
    parser.add_argument("--out", type=Path, default=Path("results/bench/trajectory_cost.json"))
    args = parser.parse_args()
    decks = None if args.deck_before is None else deck_comparison(args.deck_before, args.deck_repeats)
    rows = []
    with tempfile.TemporaryDirectory(prefix="diskimpact-bench-") as folder:
        for name in args.models:
            scene = Scene(**SCENES[name])
            timed(scene.with_(impact_velocity=0.2), folder, None)   # warm-up: imports, disk and mode tables
            seconds = {every: [] for every in [None, *args.every]}
            sizes, frames = {}, {}
            for _ in range(args.repeats):
                for every in seconds:
                    elapsed, record, size = timed(scene, folder, every)
                    seconds[every].append(elapsed)
                    sizes[every] = size
                    frames[every] = record.settings.get("trajectory_frames", 0)
            work, unit = get(record.model).work(record)
            off = statistics.median(seconds[None])
            for every, times in seconds.items():
                median = statistics.median(times)
                rows.append({"scene": name, "trajectory": every, "steps": record.steps, "work_per_step": work,
                             "work_unit": unit, "seconds_median": median, "seconds": times,
                             "throughput": record.steps * work / median, "slowdown": median / off,
                             "frames": frames[every], "dump_bytes": sizes[every]})
                label = "off" if every is None else f"every {every}"
                print(f"{name}, trajectory {label}: {median:.2f} s, {record.steps * work / median / 1e6:.1f} M{unit}/s, "
                      f"x{median / off:.2f}, {frames[every]} frames, {sizes[every] / 1e6:.1f} MB")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({
        "what": __doc__.split("\n\n")[0],
        "repeats": args.repeats,
        "rows": rows,
        "deck_without_trajectory": decks,
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
        "versions": software_versions(),
        "commit": git_commit(),
    }, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
