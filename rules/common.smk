# The scene sheet and the path of every file; no physics here.
from pathlib import Path
import shlex
import sys

from diskimpact import models, paths
from diskimpact.checkout import settle
from diskimpact.invalid_records import marks
from diskimpact.sheet import EXTENDED_STUDIES, build_sheet, expand, press_flags, seed_parts, static_name
from diskimpact.workflow_config import check_folder, results_folder

if config["profile"] not in config["profiles"]:
    raise ValueError(f"config: profile {config['profile']!r} is not one of {sorted(config['profiles'])}")
PROFILE = config["profiles"][config["profile"]]
OUT = results_folder(config, config["profile"])

# Every job calls the package through the Python that runs Snakemake, so nothing depends on PATH.
PYTHON = shlex.quote(sys.executable)
DISKIMPACT = f"{PYTHON} -m diskimpact.cli"
ANALYSIS = f"{PYTHON} -m diskimpact.analysis"
# One run per core: numerical libraries must not start threads of their own.
shell.prefix("export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1; ")

# The table --tolerance chooses from (rules/calibration.smk makes it).
CALIBRATION = config.get("calibration")
CALIBRATION_TABLE = check_folder(CALIBRATION.get("table", paths.CALIBRATION_TABLE), "calibration.table") \
    if CALIBRATION else None

# One row per impact or per sample group, every scene checked against the model registry.
SHEET = build_sheet(PROFILE, CALIBRATION_TABLE)
SEEDS = list(range(1, PROFILE["temperature_sweep"]["samples"] + 1))
# The jobs of one sample group: all its seeds, or runs of at most samples_per_job of them.
SEED_PARTS = seed_parts(SEEDS, PROFILE["temperature_sweep"].get("samples_per_job"))

# Each path pattern, once (diskimpact.paths). An impact writes its record, its series and its final configuration.
RUN = paths.RUN.format(out=OUT, study="{study}", name="{name}")
SAMPLE = paths.SAMPLE.format(out=OUT, study="{study}", name="{name}", seed="{seed}")
IMPACT_FILES = paths.IMPACT_FILES


def beside(records, role):
    """The files of `role` (series, final) written beside these records."""
    return [path[: -len(".json")] + IMPACT_FILES[role] for path in records]

wildcard_constraints:
    study=r"[a-z_]+",
    name=r"[A-Za-z0-9_.+-]+",


def records(rows):
    """Record paths of sheet rows (a group: one record per seed)."""
    paths = []
    for row in rows:
        if row.seeds is None:
            paths.append(RUN.format(study=row.study, name=row.name) + ".json")
        else:
            paths += [SAMPLE.format(study=row.study, name=row.name, seed=s) + ".json" for s in row.seeds]
    return paths


def study_records(study, **tags):
    return records(SHEET.select(study, **tags))


def model_inputs(wildcards):
    """Files whose edit reruns a row's impacts (model A: its deck), and for a row whose settings
    --tolerance chooses, the calibration table (ancient: a recalibration changes what a rerun
    would choose, but does not by itself invalidate the records made before; delete them to redo);
    and the mark of each record of the row that does not load (diskimpact.invalid_records)."""
    row = SHEET.get(wildcards.study, wildcards.name)
    inputs = list(models.get(row.model).inputs)
    if row.tolerance is not None:
        inputs.append(ancient(CALIBRATION_TABLE))
    return inputs + marks(records([row]))


def job_json(wildcards):
    """A row's job as one line of JSON (diskimpact.sheet.Sheet.job_json), for --scene -."""
    return SHEET.job_json(wildcards.study, wildcards.name)


# A clean checkout's committed results get one file time, so that the order git wrote them in
# does not make a committed output look stale (diskimpact.checkout).
settle([OUT], runs=f"{OUT}/runs")
COR = PROFILE["cor_vs_velocity"]
SWEEP = PROFILE["temperature_sweep"]

# Every record of the sheet with its series and final configuration (rule all asks for each: see
# there), so that a deleted one is made again; a profile with side_files: read keeps only those a
# table or figure reads (figure 2's series, figure 6's disk).
RUN_FILES = records([row for row in SHEET.rows if row.study not in EXTENDED_STUDIES])
if PROFILE.get("side_files", "all") == "all":
    RUN_FILES += beside(RUN_FILES, "series") + beside(RUN_FILES, "final")
else:
    RUN_FILES += beside(study_records("force_vs_compression"), "series") + \
        beside(study_records("deformed_example"), "series") + beside(study_records("deformed_example"), "final")

FIGURES = [path for number in paths.FIGURES for path in paths.figure_files(OUT, number)]
