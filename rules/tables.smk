# Records -> CSV tables and the numbers the figures and results/README.md quote.


rule cor_table:
    input:
        COR_RECORDS,
    output:
        f"{OUT}/tables/cor_T0.csv",
    shell:
        "{ANALYSIS} table {output} {input}"


rule contact_time_table:
    input:
        CONTACT_RECORDS,
    output:
        f"{OUT}/tables/contact_time.csv",
    shell:
        "{ANALYSIS} table {output} {input}"


rule force_series_table:
    input:
        FORCE_RECORDS,
    output:
        f"{OUT}/tables/force_vs_compression.csv",
    shell:
        "{ANALYSIS} force-series {output} {input}"


rule theory_curves:
    output:
        f"{OUT}/tables/theory_contact_time.csv",
    params:
        velocities=sorted(set(COR["velocities"]) | set(CONTACT["velocities"])),
    shell:
        "{ANALYSIS} theory {output} {params.velocities}"


rule summary:
    input:
        cor=rules.cor_table.output,
        contact=rules.contact_time_table.output,
        force=rules.force_series_table.output,
        avb=f"{OUT}/tables/a_vs_b.csv",
    output:
        f"{OUT}/tables/summary.json",
    shell:
        "{ANALYSIS} summary {output} --cor {input.cor} --contact {input.contact} --force {input.force} "
        "--avb {input.avb}"


rule sweep_table:
    input:
        SWEEP_RECORDS + SWEEP_REFERENCE,
    output:
        f"{OUT}/tables/temperature_sweep.csv",
    shell:
        "{ANALYSIS} table {output} {input}"


rule critical_velocity:
    input:
        rules.sweep_table.output,
    output:
        table=f"{OUT}/tables/critical_velocity.csv",
        summary=f"{OUT}/tables/critical_velocity.json",
    params:
        high=SWEEP["velocities"],
        low=SWEEP["low_velocities"],
    shell:
        "{ANALYSIS} critical {input} {output.table} {output.summary} "
        "--high {params.high} --low {params.low}"


rule a_vs_b_table:
    input:
        AVB_RECORDS,
    output:
        f"{OUT}/tables/a_vs_b.csv",
    shell:
        "{ANALYSIS} table {output} {input}"
