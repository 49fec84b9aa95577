#!/usr/bin/env bash
# Fig. 6 on a Slurm cluster: one array task per shard, then one merge.
#
#   sbatch --array=0-15 benchmarks/fig6_slurm.sh strict build fig6-strict
#   # when all tasks are done (or: sbatch --dependency=afterok:JOBID ...):
#   build/benchmarks/bench_fig6 --merge fig6-strict/shard-*.json --json fig6-strict.json
#
# Every shard runs the jobs j with j % N == i of the same job list (N = the array size), so the
# merged records are identical to a single run's, whatever N and the thread count.
#SBATCH --job-name=pcaprm-fig6
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
set -euo pipefail
profile=${1:-strict}
build=${2:-build}
out=${3:-fig6-$profile}
: "${SLURM_ARRAY_TASK_ID:?run with sbatch --array=0-(N-1)}"
count=${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array=0-(N-1)}
mkdir -p "$out"
exec "$build/benchmarks/bench_fig6" --profile "$profile" --seed 1 --quiet \
    --shard "$SLURM_ARRAY_TASK_ID/$count" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --json "$out/shard-$SLURM_ARRAY_TASK_ID.json"
