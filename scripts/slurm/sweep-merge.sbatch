#!/usr/bin/env bash
# The merge after a sweep's job array (submitted by submit-sweep.sh with afterok on the
# array): OUT/shard0 ... OUT/shard(N-1) -> OUT/merged/results.csv and manifest.json.
#SBATCH --job-name=pushsim-sweep-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
out=$1 shards=$2 pushsim=$3
dirs=()
for ((i = 0; i < shards; i++)); do dirs+=("$out/shard$i"); done
exec "$pushsim" sweep-merge "${dirs[@]}" --out "$out/merged"
