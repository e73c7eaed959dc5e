# One impact per job, one record per impact, for every model: the sheet row gives the job (the
# scene with its settings chosen, its tags), piped to --scene as one line of JSON.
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
        job=job_json,
    threads: 1
    resources:
        runtime=120,
    shell:
        "printf '%s\\n' {params.job:q} | {DISKIMPACT} impact --scene - --force --out {output.record:q} > /dev/null 2> {log:q}"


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
        job=job_json,
        pattern=lambda wc: SAMPLE.format(study=wc.study, name=wc.name, seed="{seed}") + ".json",
    threads: 1
    resources:
        runtime=240,
    shell:
        "printf '%s\\n' {params.job:q} | {DISKIMPACT} sweep --scene - --force --out {params.pattern:q} > /dev/null 2> {log:q}"
