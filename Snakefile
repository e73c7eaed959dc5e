# diskimpact workflow: scenes from config.yaml -> one impact record per job -> tables.
# Orchestration only; the physics lives in the diskimpact package.

configfile: "config.yaml"

PROFILE = config["profiles"][config["profile"]]
OUT = PROFILE["results"]
A = PROFILE["model_a"]


def fmt(value):
    return f"{value:g}"


rule all:
    input:
        f"{OUT}/tables/cor_T0_model_A.csv",


rule model_a_impact:
    output:
        record=f"{OUT}/runs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.json",
    benchmark:
        f"{OUT}/benchmarks/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.tsv"
    log:
        f"{OUT}/logs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.log",
    shell:
        "diskimpact impact --model A --radius {wildcards.radius} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seed {wildcards.seed} --out {output.record} "
        "> /dev/null 2> {log}"


rule cor_table_model_a:
    input:
        expand(f"{OUT}/runs/A/R{A['radius']}/T0/v{{velocity}}_s1.json",
               velocity=[fmt(v) for v in A["velocities"]]),
    output:
        f"{OUT}/tables/cor_T0_model_A.csv",
    shell:
        "python -m diskimpact.analysis.tables {output} {input}"
