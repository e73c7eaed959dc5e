# Tables -> figures (PNG for the report and README, PDF for print). Captions live in report/.


rule figure_cor_vs_velocity:
    input:
        rules.cor_table.output,
    output:
        png=report(f"{OUT}/figures/fig1_cor_vs_velocity.png", caption="../report/fig1.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig1_cor_vs_velocity.pdf",
    log:
        f"{OUT}/logs/figures/figure1.log",
    shell:
        "{ANALYSIS} figure1 {input:q} {output.png:q} 2> {log:q}"


rule figure_force_vs_compression:
    input:
        force=rules.force_series_table.output,
        static=rules.static_contact_table.output.table,
    output:
        png=report(f"{OUT}/figures/fig2_force_vs_compression.png", caption="../report/fig2.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig2_force_vs_compression.pdf",
    log:
        f"{OUT}/logs/figures/figure2.log",
    shell:
        "{ANALYSIS} figure2 {input.force:q} {output.png:q} --static {input.static:q} 2> {log:q}"


rule figure_contact_time:
    input:
        table=rules.contact_time_table.output,
        theory=rules.theory_curves.output,
    output:
        png=report(f"{OUT}/figures/fig3_contact_time.png", caption="../report/fig3.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig3_contact_time.pdf",
    log:
        f"{OUT}/logs/figures/figure3.log",
    shell:
        "{ANALYSIS} figure3 {input.table:q} {input.theory:q} {output.png:q} 2> {log:q}"


rule figure_cor_vs_scaled_velocity:
    input:
        sweep=rules.sweep_table.output,
        critical=rules.critical_velocity.output.table,
    output:
        png=report(f"{OUT}/figures/fig4_cor_vs_scaled_velocity.png", caption="../report/fig4.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig4_cor_vs_scaled_velocity.pdf",
    log:
        f"{OUT}/logs/figures/figure4.log",
    shell:
        "{ANALYSIS} figure4 {input.sweep:q} {input.critical:q} {output.png:q} 2> {log:q}"


rule figure_critical_velocity:
    input:
        critical=rules.critical_velocity.output.table,
        summary=rules.critical_velocity.output.summary,
    output:
        png=report(f"{OUT}/figures/fig5_critical_velocity.png", caption="../report/fig5.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig5_critical_velocity.pdf",
    log:
        f"{OUT}/logs/figures/figure5.log",
    shell:
        "{ANALYSIS} figure5 {input.critical:q} {input.summary:q} {output.png:q} 2> {log:q}"


rule figure_deformed_disk:
    input:
        record=study_records("deformed_example"),
        series=beside(study_records("deformed_example"), "series"),
        final=beside(study_records("deformed_example"), "final"),
    output:
        png=report(f"{OUT}/figures/fig6_deformed_disk.png", caption="../report/fig6.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig6_deformed_disk.pdf",
    log:
        f"{OUT}/logs/figures/figure6.log",
    shell:
        "{ANALYSIS} figure6 {input.record:q} {output.png:q} 2> {log:q}"


rule figure_a_vs_b:
    input:
        table=rules.a_vs_b_table.output,
        summary=rules.summary.output,
    output:
        png=report(f"{OUT}/figures/fig7_a_vs_b.png", caption="../report/fig7.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig7_a_vs_b.pdf",
    log:
        f"{OUT}/logs/figures/figure7.log",
    shell:
        "{ANALYSIS} figure7 {input.table:q} {output.png:q} --summary {input.summary:q} 2> {log:q}"
