# Impacts that write a trajectory: the dump (kept until its table and movie are made), the
# strain table and summary over it, and a movie (diskimpact movie).
from types import SimpleNamespace

TRAJECTORY_RUN = paths.RUN.format(out=OUT, study="trajectories", name="{name}")
TRAJECTORY_ROWS = SHEET.select("trajectories")


def trajectory_outputs(rows):
    return [f"{OUT}/{kind}/trajectories/{row.name}.{ext}" for row in rows
            for kind, ext in (("tables", "csv"), ("tables", "json"), ("movies", "gif"))]


# scenes on a target block are beyond the paper: `snakemake -j2 extended` makes them
TRAJECTORY_OUTPUTS = trajectory_outputs([r for r in TRAJECTORY_ROWS if r.fields.get("target", "wall") == "wall"])
EXTENDED_TRAJECTORY_OUTPUTS = trajectory_outputs([r for r in TRAJECTORY_ROWS if r.fields.get("target", "wall") != "wall"])

ruleorder: trajectory_impact > impact


rule trajectory_impact:
    input:
        lambda wc: model_inputs(SimpleNamespace(study="trajectories", name=wc.name)),
    output:
        **{role: TRAJECTORY_RUN + ext for role, ext in IMPACT_FILES.items()},
        # a dump is big (7.8 MB at the paper profile's every 1000 steps, results/bench/trajectory_cost.json): it goes once its table and movie exist
        dump=temp(TRAJECTORY_RUN + ".dump"),
    log:
        f"{OUT}/logs/trajectories/{{name}}.log",
    benchmark:
        f"{OUT}/benchmarks/trajectories/{{name}}.tsv"
    params:
        job=lambda wc: SHEET.job_json("trajectories", wc.name),
    threads: 1
    resources:
        runtime=120,
    shell:
        "printf '%s\\n' {params.job:q} | {DISKIMPACT} impact --scene - --force --out {output.record:q} > /dev/null 2> {log:q}"


rule trajectory_table:
    input:
        record=TRAJECTORY_RUN + ".json",
        series=TRAJECTORY_RUN + ".npz",
        dump=TRAJECTORY_RUN + ".dump",
    output:
        table=f"{OUT}/tables/trajectories/{{name}}.csv",
        summary=f"{OUT}/tables/trajectories/{{name}}.json",
    log:
        f"{OUT}/logs/tables/trajectories/{{name}}.log",
    shell:
        "{ANALYSIS} trajectory {input.record:q} {output.table:q} {output.summary:q} 2> {log:q}"


rule movie:
    input:
        record=TRAJECTORY_RUN + ".json",
        series=TRAJECTORY_RUN + ".npz",
        dump=TRAJECTORY_RUN + ".dump",
    output:
        report(f"{OUT}/movies/trajectories/{{name}}.gif", caption="../report/movie.rst", category="Movies"),
    log:
        f"{OUT}/logs/movies/{{name}}.log",
    resources:
        runtime=30,
    shell:
        "{DISKIMPACT} movie {input.record:q} --out {output:q} > {log:q} 2>&1"
