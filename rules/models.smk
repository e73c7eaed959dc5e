# One impact per job, one record per impact: -j2 keeps both cores busy, a cluster runs it unchanged.


rule model_a_impact:
    input:
        deck=DECK,
    output:
        record=f"{OUT}/runs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.json",
        series=f"{OUT}/runs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.npz",
        final=f"{OUT}/runs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.final.data",
    log:
        f"{OUT}/runs/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.log",
    benchmark:
        f"{OUT}/benchmarks/A/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.tsv"
    threads: 1
    resources:
        runtime=60,
    shell:
        "{DISKIMPACT} impact --model A --radius {wildcards.radius} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seed {wildcards.seed} --out {output.record} > /dev/null"


rule model_a_impact_dt:
    input:
        deck=DECK,
    output:
        record=f"{OUT}/runs/A_dt{{dt}}/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.json",
    wildcard_constraints:
        dt=r"[0-9.e+-]+",
    benchmark:
        f"{OUT}/benchmarks/A_dt{{dt}}/R{{radius}}/T{{temperature}}/v{{velocity}}_s{{seed}}.tsv"
    threads: 1
    resources:
        runtime=120,
    shell:
        "{DISKIMPACT} impact --model A --radius {wildcards.radius} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seed {wildcards.seed} --dt {wildcards.dt} "
        "--out {output.record} > /dev/null"


rule model_b_impact:
    output:
        record=f"{OUT}/runs/B/N{{modes}}/T{{temperature}}/v{{velocity}}_s{{seed}}.json",
        series=f"{OUT}/runs/B/N{{modes}}/T{{temperature}}/v{{velocity}}_s{{seed}}.npz",
    log:
        f"{OUT}/logs/B/N{{modes}}/T{{temperature}}/v{{velocity}}_s{{seed}}.log",
    benchmark:
        f"{OUT}/benchmarks/B/N{{modes}}/T{{temperature}}/v{{velocity}}_s{{seed}}.tsv"
    threads: 1
    resources:
        runtime=30,
    shell:
        "{DISKIMPACT} impact --model B --modes {wildcards.modes} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seed {wildcards.seed} --out {output.record} "
        "> /dev/null 2> {log}"


rule model_a_samples:
    input:
        deck=DECK,
    output:
        [f"{OUT}/runs/A_sweep/R{{radius}}/T{{temperature}}/v{{velocity}}/s{seed}.json" for seed in SEEDS],
    log:
        f"{OUT}/logs/A_sweep/R{{radius}}/T{{temperature}}/v{{velocity}}.log",
    benchmark:
        f"{OUT}/benchmarks/A_sweep/R{{radius}}/T{{temperature}}/v{{velocity}}.tsv"
    params:
        pattern=lambda wc: f"{OUT}/runs/A_sweep/R{wc.radius}/T{wc.temperature}/v{wc.velocity}/s{{seed}}.json",
        seeds=f"1-{len(SEEDS)}",
        dt=SWEEP["model_a_dt"],
    threads: 1
    resources:
        runtime=120,
    shell:
        "{DISKIMPACT} sweep --model A --radius {wildcards.radius} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seeds {params.seeds} --dt {params.dt} "
        "--out '{params.pattern}' "
        "> /dev/null 2> {log}"


rule model_b_samples:
    output:
        [f"{OUT}/runs/B_sweep/N{{modes}}/T{{temperature}}/v{{velocity}}/s{seed}.json" for seed in SEEDS],
    log:
        f"{OUT}/logs/B_sweep/N{{modes}}/T{{temperature}}/v{{velocity}}.log",
    benchmark:
        f"{OUT}/benchmarks/B_sweep/N{{modes}}/T{{temperature}}/v{{velocity}}.tsv"
    params:
        pattern=lambda wc: f"{OUT}/runs/B_sweep/N{wc.modes}/T{wc.temperature}/v{wc.velocity}/s{{seed}}.json",
        seeds=f"1-{len(SEEDS)}",
    threads: 1
    resources:
        runtime=60,
    shell:
        "{DISKIMPACT} sweep --model B --modes {wildcards.modes} --velocity {wildcards.velocity} "
        "--temperature {wildcards.temperature} --seeds {params.seeds} --out '{params.pattern}' "
        "> /dev/null 2> {log}"


def variant_flags(wildcards):
    """a100 -> --wall-decay 100, rot30 -> --lattice-angle 30."""
    knob = wildcards.knob
    if knob.startswith("rot"):
        return f"--lattice-angle {knob[3:]}"
    return f"--wall-decay {knob[1:]}"


rule model_a_variant:
    input:
        deck=DECK,
    output:
        record=f"{OUT}/runs/A_variants/{{knob}}/R{{radius}}/v{{velocity}}.json",
    wildcard_constraints:
        knob=r"(a|rot)[0-9.e+-]+",
    params:
        flags=variant_flags,
    threads: 1
    resources:
        runtime=60,
    shell:
        "{DISKIMPACT} impact --model A --radius {wildcards.radius} --velocity {wildcards.velocity} "
        "{params.flags} --out {output.record} > /dev/null"


rule model_b_variant:
    output:
        record=f"{OUT}/runs/B_variants/a{{wall_decay}}/N{{modes}}/v{{velocity}}.json",
    params:
        dt=AVB["model_b_dt"],
    threads: 1
    resources:
        runtime=30,
    shell:
        "{DISKIMPACT} impact --model B --modes {wildcards.modes} --velocity {wildcards.velocity} "
        "--wall-decay {wildcards.wall_decay} --dt {params.dt} --out {output.record} > /dev/null"
