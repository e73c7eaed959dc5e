# Records -> CSV tables and the numbers the figures and results/README.md quote.


rule cor_table:
    input:
        study_records("cor_vs_velocity"),
    output:
        f"{OUT}/tables/cor_T0.csv",
    log:
        f"{OUT}/logs/tables/cor_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


rule random_network_table:
    input:
        study_records("random_network"),
    output:
        f"{OUT}/tables/random_network.csv",
    log:
        f"{OUT}/logs/tables/random_network_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


rule oblique_table:
    input:
        study_records("oblique"),
    output:
        f"{OUT}/tables/oblique.csv",
    log:
        f"{OUT}/logs/tables/oblique_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


rule contact_time_table:
    input:
        study_records("contact_time"),
    output:
        f"{OUT}/tables/contact_time.csv",
    log:
        f"{OUT}/logs/tables/contact_time_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


rule force_series_table:
    input:
        records=study_records("force_vs_compression"),
        series=beside(study_records("force_vs_compression"), "series"),
    output:
        f"{OUT}/tables/force_vs_compression.csv",
    log:
        f"{OUT}/logs/tables/force_series_table.log",
    shell:
        "{ANALYSIS} force-series {output:q} {input.records:q} 2> {log:q}"


rule theory_curves:
    output:
        f"{OUT}/tables/theory_contact_time.csv",
    log:
        f"{OUT}/logs/tables/theory_curves.log",
    params:
        velocities=sorted(set(COR["velocities"]) | set(PROFILE["contact_time"]["velocities"])),
    shell:
        "{ANALYSIS} theory {output:q} {params.velocities} 2> {log:q}"


rule summary:
    input:
        cor=rules.cor_table.output,
        contact=rules.contact_time_table.output,
        force=rules.force_series_table.output,
        avb=f"{OUT}/tables/a_vs_b.csv",
    output:
        f"{OUT}/tables/summary.json",
    log:
        f"{OUT}/logs/tables/summary.log",
    shell:
        "{ANALYSIS} summary {output:q} --cor {input.cor:q} --contact {input.contact:q} "
        "--force {input.force:q} --avb {input.avb:q} 2> {log:q}"


rule sweep_table:
    input:
        study_records("temperature_sweep"),
    output:
        f"{OUT}/tables/temperature_sweep.csv",
    log:
        f"{OUT}/logs/tables/sweep_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


rule critical_velocity:
    input:
        rules.sweep_table.output,
    output:
        table=f"{OUT}/tables/critical_velocity.csv",
        summary=f"{OUT}/tables/critical_velocity.json",
    log:
        f"{OUT}/logs/tables/critical_velocity.log",
    params:
        high=SWEEP["velocities"],
        low=SWEEP["low_velocities"],
    shell:
        "{ANALYSIS} critical {input:q} {output.table:q} {output.summary:q} "
        "--high {params.high} --low {params.low} 2> {log:q}"


rule a_vs_b_table:
    input:
        study_records("a_vs_b"),
    output:
        f"{OUT}/tables/a_vs_b.csv",
    log:
        f"{OUT}/logs/tables/a_vs_b_table.log",
    shell:
        "{ANALYSIS} table {output:q} {input:q} 2> {log:q}"


# The static contact law (figure 2's static panels): one job per model (one that presses) and radius.
STATIC = PROFILE["static_contact"]
PRESSING_MODELS = [model.name for model in models.all_models() if model.presses]
STATIC_RUNS = [f"{OUT}/static/{entry['model']}_R{radius}.csv" for entry in STATIC["models"] for radius in entry["radius"]]


rule static_contact_run:
    input:
        lambda wc: list(models.get(wc.model).press_inputs),
    output:
        csv=f"{OUT}/static/{{model}}_R{{radius}}.csv",
        json=f"{OUT}/static/{{model}}_R{{radius}}.json",
    log:
        f"{OUT}/logs/static/{{model}}_R{{radius}}.log",
    wildcard_constraints:
        model="|".join(PRESSING_MODELS),
        radius=r"[0-9]+",
    params:
        loads=" ".join(repr(x) for x in STATIC["loads"]),
    threads: 1
    resources:  # model L, R = 80: 275 MB, 17-33 s a load; R = 160 (the paper's largest) extrapolates to ~0.9 GB, ~80 s
        runtime=60,
        mem_mb=4000,
    shell:
        "{DISKIMPACT} press --model {wildcards.model} --radius {wildcards.radius} "
        "--loads {params.loads} --out {output.csv:q} 2> {log:q}"


rule static_contact_table:
    input:
        STATIC_RUNS,
    output:
        table=f"{OUT}/tables/static_contact.csv",
        summary=f"{OUT}/tables/static_contact.json",
    log:
        f"{OUT}/logs/tables/static_contact.log",
    shell:
        "{ANALYSIS} static-contact {output.table:q} {output.summary:q} {input:q} 2> {log:q}"


# Beyond the paper (`snakemake -j2 extended`): the static law on smooth rims, one job per disk.
SMOOTH = PROFILE.get("smooth_static")
SMOOTH_RUNS = {static_name(fields): fields for entry in (SMOOTH or {}).get("models", []) for fields in expand(entry)}


rule smooth_static_run:
    input:
        lambda wc: list(models.get(SMOOTH_RUNS[wc.name]["model"]).press_inputs),
    output:
        csv=f"{OUT}/static/smooth/{{name}}.csv",
        json=f"{OUT}/static/smooth/{{name}}.json",
    log:
        f"{OUT}/logs/static/smooth/{{name}}.log",
    wildcard_constraints:
        name="|".join(SMOOTH_RUNS) or "no-smooth-static",
    params:
        loads=" ".join(repr(x) for x in (SMOOTH or {"loads": []})["loads"]),
        flags=lambda wc: press_flags(SMOOTH_RUNS[wc.name]),
    threads: 1
    resources:  # model L, R = 160, random: 90k points, their build 30 s and nine loads about 2 min
        runtime=60,
        mem_mb=4000,
    shell:
        "{DISKIMPACT} press {params.flags} --loads {params.loads} --out {output.csv:q} 2> {log:q}"


rule smooth_static_table:
    input:
        [f"{OUT}/static/smooth/{name}.csv" for name in SMOOTH_RUNS],
    output:
        table=f"{OUT}/tables/smooth_static.csv",
        summary=f"{OUT}/tables/smooth_static_summary.json",
    log:
        f"{OUT}/logs/tables/smooth_static.log",
    shell:
        "{ANALYSIS} smooth-static {output.table:q} {output.summary:q} {input:q} 2> {log:q}"
