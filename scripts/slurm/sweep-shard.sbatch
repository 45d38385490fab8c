#!/usr/bin/env bash
# One shard of a sweep per task of a Slurm job array (submitted by submit-sweep.sh):
#   sbatch --array=0-$((N-1)) sweep-shard.sbatch SPEC OUT N PUSHSIM
# Task I runs the cases I, I + N, ... into OUT/shardI on the task's CPUs. --resume makes a
# requeued or resubmitted task skip the cases it already finished.
#SBATCH --job-name=pushsim-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
spec=$1 out=$2 shards=$3 pushsim=$4
i=${SLURM_ARRAY_TASK_ID:?run this as a Slurm array task}
exec "$pushsim" sweep "$spec" --out "$out/shard$i" --shard "$i/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume
