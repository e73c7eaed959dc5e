# One impact per job, one record per impact, for every model: the sheet row gives the arguments.
# -j2 keeps both cores busy; a cluster runs it unchanged.


rule impact:
    input:
        model_inputs,
    output:
        **{role: RUN + ext for role, ext in IMPACT_FILES.items()},
    log:
        f"{OUT}/logs/{{study}}/{{name}}.log",
    benchmark:
        f"{OUT}/benchmarks/{{study}}/{{name}}.tsv"
    params:
        args=run_args,
    threads: 1
    resources:
        runtime=120,
    shell:
        "{DISKIMPACT} impact {params.args} --out {output.record:q} > /dev/null 2> {log:q}"


rule samples:
    input:
        model_inputs,
    output:
        [SAMPLE.replace("{seed}", str(seed)) + ext for seed in SEEDS for ext in IMPACT_FILES.values()],
    log:
        f"{OUT}/logs/{{study}}/{{name}}.log",
    benchmark:
        f"{OUT}/benchmarks/{{study}}/{{name}}.tsv"
    params:
        args=run_args,
        pattern=lambda wc: SAMPLE.format(study=wc.study, name=wc.name, seed="{seed}") + ".json",
    threads: 1
    resources:
        runtime=240,
    shell:
        "{DISKIMPACT} sweep {params.args} --out {params.pattern:q} > /dev/null 2> {log:q}"
