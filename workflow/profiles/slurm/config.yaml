# Snakemake 7.21 on Slurm: snakemake -s workflow/Snakefile -d OUT --profile workflow/profiles/slurm
# (docs/CLUSTER.md). USER must be set in the environment: 7.21 reads it.
slurm: true
jobs: 100                         # chains in the queue at once
# 7.21 turns any rate above 1 into one check every 33 s.
max-status-checks-per-second: 1
latency-wait: 60                  # a shared filesystem may show outputs late
rerun-incomplete: true
# A chain's replays run side by side on at most this many cores of its
# node: Snakemake 7.21 sizes a group job as the widest layer that fits in
# these limits, and its runtime as the sum of the layers (the Snakefile's
# per-job minutes).
cores: 2
resources:
  - mem_mb=2000
# No slurm_account: without slurmdbd, 7.21's account check fails; the
# partition is the cluster's default unless slurm_partition=... is added.
