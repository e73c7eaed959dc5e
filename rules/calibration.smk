# Speed against accuracy: `snakemake -j2 calibrate` runs every calibration point of config.yaml's
# `calibration` section (one job per base, temperature and velocity), merges them into the table
# that --tolerance chooses from, and draws figures 8 (cost against error) and 9 (stability map).
from pathlib import Path

from diskimpact.calibration import build_plan

CALIBRATION_DIR = str(Path(CALIBRATION_TABLE).parent) if CALIBRATION else None
CALIBRATION_POINTS = {point.name: point for point in build_plan(CALIBRATION)} if CALIBRATION else {}
CALIBRATION_OUTPUTS = [f"{CALIBRATION_DIR}/{name}" for name in paths.CALIBRATION_OUTPUTS] if CALIBRATION else []


rule calibrate:
    input:
        CALIBRATION_TABLE,
        CALIBRATION_OUTPUTS,
        # every point by name, so that a deleted one is made again (see rule all)
        [f"{CALIBRATION_DIR}/points/{name}.json" for name in CALIBRATION_POINTS],


rule calibration_point:
    input:
        lambda wc: list(models.get(CALIBRATION_POINTS[wc.point].scene["model"]).inputs),
    output:
        f"{CALIBRATION_DIR}/points/{{point}}.json",
    log:
        f"{CALIBRATION_DIR}/logs/{{point}}.log",
    params:
        spec=lambda wc: CALIBRATION_POINTS[wc.point].to_json(),
    wildcard_constraints:
        point=r"[A-Za-z0-9_.+-]+",
    threads: 1
    shell:
        "{PYTHON} -m diskimpact.calibration point {params.spec:q} --out {output:q} 2> {log:q}"


rule calibration_table:
    input:  # ancient: a fresh clone's checkout order must not make the committed table look stale
        [ancient(f"{CALIBRATION_DIR}/points/{name}.json") for name in CALIBRATION_POINTS],
    output:
        CALIBRATION_TABLE,
        str(Path(CALIBRATION_TABLE).with_suffix(".json")) if CALIBRATION else [],
    log:
        f"{CALIBRATION_DIR}/logs/table.log",
    shell:
        "{PYTHON} -m diskimpact.calibration table {input:q} --out {output[0]:q} 2> {log:q}"


rule calibration_figures:
    input:
        CALIBRATION_TABLE,
    output:
        CALIBRATION_OUTPUTS,
    log:
        f"{CALIBRATION_DIR}/logs/figures.log",
    shell:
        "{ANALYSIS} calibration {input:q} {CALIBRATION_DIR:q} 2> {log:q}"
