"""Verification: rerun a seeded random share of the records whose settings --tolerance chose,
at the paper's settings, and check that each study kept the tolerance it promised.

    python -m diskimpact.verification run RUNS_FOLDER --fraction 0.05 --seed 1 --part 0 --parts 2 --out P0.json
    python -m diskimpact.verification table P0.json P1.json --out verification.csv
    python -m diskimpact.verification check verification.csv     # exit 1 if a study failed

The share is of each study's records under RUNS_FOLDER (0.05: 5 %, at least one), drawn
among its tuned ones (a record made at the paper's settings would rerun to itself). For a T = 0 record the
difference is the record's own measure (the COR's absolute difference, or the relative one
of the contact time or peak force) and must stay within its tolerance plus the calibrated
error of the paper's settings there (they are not the truth either). A T > 0 sample is
chaotic (the paper's time step gives another trajectory), so per study the paired mean
difference of its reruns must stay within the tolerance plus three standard errors (for a
bound relative to the standard error, standard_error=F, the largest bias a record was promised,
its predicted_error); the largest single difference is reported beside it.
"""

import argparse
import csv
import json
import math
from pathlib import Path
import random
import statistics
import sys

from . import models
from .csv_files import write_csv
from .runner import run_impact
from .record import load_record
from .scene import Scene, SceneError

COLUMNS = ("study", "temperature", "records", "checked", "measure", "tolerance", "largest_difference",
           "worst_record", "mean_difference", "standard_error", "largest_paper_error", "bound",
           "largest_predicted", "passed", "seconds_tuned", "seconds_paper")


def picks(runs, fraction, seed):
    """(record paths to verify, how many records there are): per study (the first folder
    under `runs`), round(fraction x its records), at least one, drawn among its tuned ones."""
    runs = Path(runs)
    paths = sorted(runs.rglob("*.json"))
    studies = {}
    for path in paths:
        studies.setdefault(path.relative_to(runs).parts[0], []).append(path)
    chosen = []
    generator = random.Random(seed)
    for study, members in sorted(studies.items()):
        tuned = [p for p in members if _tuned(p)]
        count = min(len(tuned), max(1, round(fraction * len(members))))
        chosen += generator.sample(tuned, count) if tuned else []
    return sorted(chosen), len(paths)


def _tuned(path):
    record = load_record(path)
    return bool(record.tolerance and record.tolerance.get("settings"))


def paper_error(record):
    """The calibrated error of the paper's settings where `record` was calibrated (0 if the
    table has no row for them): the paper's settings are not the truth either (model B's
    paper step is 3.5e-4 off its converged COR at 0.3c), so a tuned run may differ from them
    by its tolerance plus this. No credit (0) either where the table the record names is gone,
    bad, or not the one it names (its sha256, calibration_sha256, differs: recalibrated since)."""
    from . import tolerance

    choice = record.tolerance
    if not choice.get("base"):
        return 0.0
    try:
        rows, digest = tolerance._table(choice["calibration_table"])
    except SceneError:
        return 0.0
    if digest != choice.get("calibration_sha256"):
        return 0.0
    spec = models.get(record.model)
    column = tolerance.Tolerance(choice["measure"], choice["tolerance"]).column
    errors = [r[column] for r in rows if r["base"] == choice["base"]
              and r["temperature"] == (choice.get("calibrated_temperature") or 0.0)
              and r["impact_velocity"] in choice.get("calibrated_velocities", [])
              and r["tunable"] and r[column] is not None and tolerance._is_default(spec, r["settings"])]
    return max(errors, default=0.0)


def difference(record, rerun):
    measure = record.tolerance["measure"]
    if measure in ("cor", "standard_error"):  # standard_error bounds the COR's bias
        return record.cor - rerun.cor
    return getattr(record, measure) / getattr(rerun, measure) - 1


def run_part(runs, fraction, seed, part, parts, out, progress=print):
    chosen, total = picks(runs, fraction, seed)
    mine = chosen[part::parts]
    results = []
    for number, path in enumerate(mine, 1):
        record = load_record(path)
        paper = Scene(**record.curve_params)
        rerun = run_impact(paper)
        results.append({"record": str(path), "study": record.tags.get("study", "?"),
                        "temperature": record.params["temperature"], "measure": record.tolerance["measure"],
                        "tolerance": record.tolerance["tolerance"],
                        "predicted_error": record.tolerance["predicted_error"],
                        "difference": difference(record, rerun), "seconds_tuned": record.wall_seconds,
                        "seconds_paper": rerun.wall_seconds, "settings": record.tolerance["settings"]})
        progress(f"[{number}/{len(mine)}] {path}: difference {results[-1]['difference']:.3g} "
                 f"(tolerance {results[-1]['tolerance']:g})")
    data = {"records": total, "picked": len(chosen), "fraction": fraction, "seed": seed, "results": results}
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    Path(out).write_text(json.dumps(data, indent=1) + "\n")


def summarise(parts):
    """One row per (study, T = 0 or T > 0) of the reruns in the part files."""
    results, total = [], 0
    for name in parts:
        data = json.loads(Path(name).read_text())
        results += data["results"]
        total = data["records"]
    groups = {}
    for r in results:
        groups.setdefault((r["study"], "T > 0" if r["temperature"] > 0 else "T = 0", r["measure"]), []).append(r)
    rows = []
    for (study, temperature, measure), members in sorted(groups.items()):
        differences = [r["difference"] for r in members]
        # a bound relative to the standard error promised each record its predicted bias
        tolerance = (max(r["predicted_error"] for r in members) if measure == "standard_error"
                     else min(r["tolerance"] for r in members))
        row = {"study": study, "temperature": temperature, "records": total, "checked": len(members),
               "measure": measure, "tolerance": tolerance,
               "largest_difference": max(abs(d) for d in differences),
               "mean_difference": statistics.fmean(differences),
               "largest_predicted": max(r["predicted_error"] for r in members),
               "seconds_tuned": sum(r["seconds_tuned"] for r in members),
               "seconds_paper": sum(r["seconds_paper"] for r in members)}
        if temperature == "T > 0":
            se = statistics.stdev(differences) / math.sqrt(len(differences)) if len(differences) > 1 else math.inf
            row["standard_error"] = se
            row["bound"] = tolerance + 3 * se
            row["passed"] = abs(row["mean_difference"]) <= row["bound"]
            row["worst_record"] = max(members, key=lambda r: abs(r["difference"]))["record"]
        else:
            # each run against its tolerance plus the paper settings' own calibrated error
            margins = [(abs(r["difference"]) - r["tolerance"] - _paper_error_of(r), r) for r in members]
            margin, worst = max(margins, key=lambda pair: pair[0])
            row["largest_paper_error"] = max(_paper_error_of(r) for r in members)
            row["bound"] = worst["tolerance"] + _paper_error_of(worst)
            row["worst_record"] = worst["record"]
            row["passed"] = margin <= 0
        rows.append(row)
    return rows


def _paper_error_of(result):
    """paper_error of the record a part file's result reran (read again: the parts store paths)."""
    if "paper_error" not in result:
        result["paper_error"] = paper_error(load_record(result["record"]))
    return result["paper_error"]


def write_table(parts, out):
    rows = summarise(parts)
    write_csv(out, rows, COLUMNS)
    return rows


def check(table):
    with Path(table).open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    if not rows:
        print("verification failed: nothing to verify (no record's settings were chosen by --tolerance)",
              file=sys.stderr)
        return 1
    failed = [r for r in rows if r["passed"] != "True"]
    for r in failed:
        print(f"verification failed: {r['study']} ({r['temperature']}): difference "
              f"{r['largest_difference'] if r['temperature'] == 'T = 0' else r['mean_difference']} "
              f"exceeds {r['bound']}", file=sys.stderr)
    return 1 if failed else 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m diskimpact.verification", description=__doc__.split("\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="rerun one part of the picked records at the paper's settings")
    run.add_argument("runs")
    run.add_argument("--fraction", type=float, default=0.05)
    run.add_argument("--seed", type=int, default=1)
    run.add_argument("--part", type=int, default=0)
    run.add_argument("--parts", type=int, default=1)
    run.add_argument("--out", required=True)
    table = commands.add_parser("table", help="merge the parts into the verification table")
    table.add_argument("parts", nargs="+")
    table.add_argument("--out", required=True)
    checker = commands.add_parser("check", help="exit 1 if a study exceeded its tolerance")
    checker.add_argument("table")
    args = parser.parse_args(argv)
    if args.command == "run":
        run_part(args.runs, args.fraction, args.seed, args.part, args.parts, args.out,
                 lambda text: print(text, file=sys.stderr, flush=True))
        return 0
    if args.command == "table":
        write_table(args.parts, args.out)
        return 0
    return check(args.table)


if __name__ == "__main__":
    sys.exit(main())
