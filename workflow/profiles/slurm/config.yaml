# Snakemake 7.21 on Slurm: snakemake -s workflow/Snakefile -d OUT --profile workflow/profiles/slurm
# (docs/CLUSTER.md). USER must be set in the environment: 7.21 reads it.
slurm: true
jobs: 100                         # chains in the queue at once
# 7.21 turns any rate above 1 into one check every 33 s.
max-status-checks-per-second: 1
latency-wait: 60                  # a shared filesystem may show outputs late
rerun-incomplete: true
default-resources:
  - runtime=240                   # minutes per chain: an hour of traffic takes about one
  - mem_mb=1000
# No slurm_account: without slurmdbd, 7.21's account check fails; the
# partition is the cluster's default unless slurm_partition=... is added.
