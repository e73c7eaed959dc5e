# Tables -> figures (PNG for the report and README, PDF for print). Captions live in report/. Figure N is
# one name throughout: rule figureN, `python -m diskimpact.analysis figureN`, its log figureN.log, its
# caption report/figN.rst and its files paths.FIGURES[N] (figN_...png, .pdf).


rule figure1:
    input:
        rules.cor_table.output,
    output:
        png=report(paths.figure_files(OUT, 1)[0], caption="../report/fig1.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 1)[1],
    log:
        f"{OUT}/logs/figures/figure1.log",
    shell:
        "{ANALYSIS} figure1 {input:q} {output.png:q} 2> {log:q}"


rule figure2:
    input:
        force=rules.force_series_table.output,
        static=rules.static_contact_table.output.table,
    output:
        png=report(paths.figure_files(OUT, 2)[0], caption="../report/fig2.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 2)[1],
    log:
        f"{OUT}/logs/figures/figure2.log",
    shell:
        "{ANALYSIS} figure2 {input.force:q} {output.png:q} --static {input.static:q} 2> {log:q}"


rule figure3:
    input:
        table=rules.contact_time_table.output,
        theory=rules.theory_curves.output,
    output:
        png=report(paths.figure_files(OUT, 3)[0], caption="../report/fig3.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 3)[1],
    log:
        f"{OUT}/logs/figures/figure3.log",
    shell:
        "{ANALYSIS} figure3 {input.table:q} {input.theory:q} {output.png:q} 2> {log:q}"


rule figure4:
    input:
        sweep=rules.sweep_table.output,
        critical=rules.critical_velocity.output.table,
    output:
        png=report(paths.figure_files(OUT, 4)[0], caption="../report/fig4.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 4)[1],
    log:
        f"{OUT}/logs/figures/figure4.log",
    shell:
        "{ANALYSIS} figure4 {input.sweep:q} {input.critical:q} {output.png:q} 2> {log:q}"


rule figure5:
    input:
        critical=rules.critical_velocity.output.table,
        summary=rules.critical_velocity.output.summary,
    output:
        png=report(paths.figure_files(OUT, 5)[0], caption="../report/fig5.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 5)[1],
    log:
        f"{OUT}/logs/figures/figure5.log",
    shell:
        "{ANALYSIS} figure5 {input.critical:q} {input.summary:q} {output.png:q} 2> {log:q}"


rule figure6:
    input:
        record=study_records("deformed_example"),
        series=beside(study_records("deformed_example"), "series"),
        final=beside(study_records("deformed_example"), "final"),
    output:
        png=report(paths.figure_files(OUT, 6)[0], caption="../report/fig6.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 6)[1],
    log:
        f"{OUT}/logs/figures/figure6.log",
    shell:
        "{ANALYSIS} figure6 {input.record:q} {output.png:q} 2> {log:q}"


rule figure7:
    input:
        table=rules.a_vs_b_table.output,
        summary=rules.summary.output,
    output:
        png=report(paths.figure_files(OUT, 7)[0], caption="../report/fig7.rst", category="Figures"),
        pdf=paths.figure_files(OUT, 7)[1],
    log:
        f"{OUT}/logs/figures/figure7.log",
    shell:
        "{ANALYSIS} figure7 {input.table:q} {output.png:q} --summary {input.summary:q} 2> {log:q}"


# Beyond the paper: `snakemake -j2 extended` (a profile without a random_network study has nothing to make).
rule figure10:
    input:
        random=rules.random_network_table.output,
        triangular=rules.cor_table.output,
    output:
        png=report(paths.figure_files(OUT, 10)[0], caption="../report/fig10.rst", category="Beyond the paper"),
        pdf=paths.figure_files(OUT, 10)[1],
        summary=f"{OUT}/tables/random_network_summary.json",
    log:
        f"{OUT}/logs/figures/figure10.log",
    shell:
        "{ANALYSIS} figure10 {input.random:q} {input.triangular:q} {output.png:q} --summary {output.summary:q} 2> {log:q}"


rule figure11:
    input:
        smooth=rules.smooth_static_table.output.table,
        faceted=rules.static_contact_table.output.table,
    output:
        png=report(paths.figure_files(OUT, 11)[0], caption="../report/fig11.rst", category="Beyond the paper"),
        pdf=paths.figure_files(OUT, 11)[1],
    log:
        f"{OUT}/logs/figures/figure11.log",
    shell:
        "{ANALYSIS} figure11 {input.smooth:q} {input.faceted:q} {output.png:q} 2> {log:q}"


rule figure12:
    input:
        rules.oblique_table.output,
    output:
        png=report(paths.figure_files(OUT, 12)[0], caption="../report/fig12.rst", category="Beyond the paper"),
        pdf=paths.figure_files(OUT, 12)[1],
        summary=f"{OUT}/tables/oblique_summary.json",
    log:
        f"{OUT}/logs/figures/figure12.log",
    shell:
        "{ANALYSIS} figure12 {input:q} {output.png:q} --summary {output.summary:q} 2> {log:q}"


rule extended:
    input:
        (paths.figure_files(OUT, 10) + [f"{OUT}/tables/random_network_summary.json"]) if "random_network" in PROFILE else [],
        (paths.figure_files(OUT, 11) + [f"{OUT}/tables/smooth_static_summary.json"]) if SMOOTH else [],
        (paths.figure_files(OUT, 12) + [f"{OUT}/tables/oblique_summary.json"]) if "oblique" in PROFILE else [],
        lambda wildcards: EXTENDED_TRAJECTORY_OUTPUTS,   # the trajectories of scenes on a target block (rules/trajectories.smk)
