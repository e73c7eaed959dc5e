# `snakemake -j2 verify`: rerun a seeded random share of the records whose settings --tolerance
# chose, at the paper's settings, and fail if a study's difference exceeds its tolerance
# (config.yaml `verification`). Not part of `all`: it costs what the paper's settings cost.
VERIFICATION = config.get("verification", {"fraction": 0.05, "seed": 1, "parts": 2})
VERIFICATION_PARTS = [f"{OUT}/verification/part{k}.json" for k in range(VERIFICATION["parts"])]


rule verify:
    input:
        f"{OUT}/tables/verification.csv",
    output:
        touch(f"{OUT}/verification/passed"),
    log:
        f"{OUT}/logs/verification/check.log",
    shell:
        "{PYTHON} -m diskimpact.verification check {input:q} 2> {log:q}"


rule verification_part:
    input:
        records(SHEET.rows),
    output:
        f"{OUT}/verification/part{{part}}.json",
    log:
        f"{OUT}/logs/verification/part{{part}}.log",
    params:
        fraction=VERIFICATION["fraction"],
        seed=VERIFICATION["seed"],
        parts=VERIFICATION["parts"],
        runs=f"{OUT}/runs",
    wildcard_constraints:
        part=r"\d+",
    threads: 1
    shell:
        "{PYTHON} -m diskimpact.verification run {params.runs:q} --fraction {params.fraction} "
        "--seed {params.seed} --part {wildcards.part} --parts {params.parts} --out {output:q} 2> {log:q}"


rule verification_table:
    input:
        VERIFICATION_PARTS,
    output:
        f"{OUT}/tables/verification.csv",
    log:
        f"{OUT}/logs/verification/table.log",
    shell:
        "{PYTHON} -m diskimpact.verification table {input:q} --out {output:q} 2> {log:q}"
