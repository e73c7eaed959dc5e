# snakemake --profile profiles/slurm --config profile=paper
# Needs the executor plugin in the same venv: .venv/bin/pip install -e .[slurm] (pinned in pyproject.toml).
# Check the plan first: snakemake --profile profiles/slurm -n --config profile=paper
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
  runtime: 60          # minutes; impact, samples and static_contact_run set their own
