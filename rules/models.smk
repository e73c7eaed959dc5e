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


# A sample group's seeds in one job (rule samples), or with samples_per_job in several
# (samples_s1_5, samples_s6_10, ...), so that no job of a slow point runs for minutes on end.
for part in SEED_PARTS:
    suffix = "" if len(SEED_PARTS) == 1 else f"_s{part[0]}_{part[-1]}"

    rule:
        name:
            f"samples{suffix}"
        input:
            model_inputs,
        output:
            [SAMPLE.replace("{seed}", str(seed)) + ext for seed in part for ext in IMPACT_FILES.values()],
        log:
            f"{OUT}/logs/{{study}}/{{name}}{suffix}.log",
        benchmark:
            f"{OUT}/benchmarks/{{study}}/{{name}}{suffix}.tsv"
        params:
            job=job_json,
            pattern=lambda wc: SAMPLE.format(study=wc.study, name=wc.name, seed="{seed}") + ".json",
            seeds=",".join(str(seed) for seed in part),
        threads: 1
        resources:
            runtime=240,
        shell:
            "printf '%s\\n' {params.job:q} | {DISKIMPACT} sweep --scene - --seeds {params.seeds:q} --force "
            "--out {params.pattern:q} > /dev/null 2> {log:q}"
