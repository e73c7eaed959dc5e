# diskimpact workflow: config.yaml -> one impact record per job -> tables -> figures.
# Orchestration only; the physics lives in the diskimpact package.
#
#   snakemake -j2                              # quick profile
#   snakemake -j2 --config profile=paper       # the paper's settings, into results/
#   snakemake -j2 results/quick/figures/fig1_cor_vs_velocity.png   # one target
#   snakemake -j2 calibrate                    # speed against accuracy: the table --tolerance reads
#   snakemake -j2 verify --config profile=paper   # rerun 5 % at the paper's settings, check the tolerances
#   snakemake --report results/report.html     # browsable report of the figures


from snakemake.utils import min_version

from diskimpact import paths, workflow_config

min_version("9.0")

configfile: "config.yaml"
# The schema with strict numbers (6.0 is no integer, NaN no number): diskimpact.workflow_config.
workflow_config.validate(config, paths.schema("config.schema.yaml"))

include: "rules/common.smk"
include: "rules/models.smk"
include: "rules/tables.smk"
include: "rules/figures.smk"
include: "rules/calibration.smk"
include: "rules/verify.smk"
include: "rules/trajectories.smk"


rule all:
    input:
        FIGURES,
        f"{OUT}/tables/summary.json",
        f"{OUT}/tables/critical_velocity.json",
        # Every run the tables read, asked for by name: Snakemake remakes a deleted intermediate
        # file only when a job after it reruns anyway (snakemake/snakemake#1978).
        RUN_FILES,
        STATIC_RUNS,
        TRAJECTORY_OUTPUTS,
