# Tables -> figures (PNG for the report and README, PDF for print). Captions live in report/.


rule figure_cor_vs_velocity:
    input:
        rules.cor_table.output,
    output:
        png=report(f"{OUT}/figures/fig1_cor_vs_velocity.png", caption="../report/fig1.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig1_cor_vs_velocity.pdf",
    shell:
        "{ANALYSIS} figure1 {input} {output.png}"


rule figure_force_vs_compression:
    input:
        rules.force_series_table.output,
    output:
        png=report(f"{OUT}/figures/fig2_force_vs_compression.png", caption="../report/fig2.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig2_force_vs_compression.pdf",
    shell:
        "{ANALYSIS} figure2 {input} {output.png}"


rule figure_contact_time:
    input:
        table=rules.contact_time_table.output,
        theory=rules.theory_curves.output,
    output:
        png=report(f"{OUT}/figures/fig3_contact_time.png", caption="../report/fig3.rst", category="Figures"),
        pdf=f"{OUT}/figures/fig3_contact_time.pdf",
    shell:
        "{ANALYSIS} figure3 {input.table} {input.theory} {output.png}"
