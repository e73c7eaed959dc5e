# snakemake --profile profiles/slurm --config profile=paper
# Needs the executor plugin in the same venv: .venv/bin/pip install snakemake-executor-plugin-slurm
# Each impact is one single-core job; edit the partition and account for your cluster.
executor: slurm
jobs: 200
latency-wait: 60
rerun-incomplete: true
default-resources:
  slurm_partition: "standard"
  slurm_account: "CHANGE_ME"
  cpus_per_task: 1
  mem_mb: 2000
  runtime: 60          # minutes; the model rules set their own
