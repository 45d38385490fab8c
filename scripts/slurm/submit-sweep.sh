#!/usr/bin/env bash
# Submits a sweep to Slurm: a job array with one shard per task, and a merge job that starts
# when every task succeeded (afterok).
#   scripts/slurm/submit-sweep.sh SPEC OUT SHARDS [CPUS_PER_TASK] [--wait]
# OUT must be on a file system every node sees. --wait returns when the merge has ended, with
# its exit code. Environment: PUSHSIM (default build/bin/pushsim of this checkout).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here="$root/scripts/slurm"
wait=()
args=()
for a in "$@"; do
  if [ "$a" = --wait ]; then wait=(--wait); else args+=("$a"); fi
done
if [ ${#args[@]} -lt 3 ]; then
  echo "usage: $0 SPEC OUT SHARDS [CPUS_PER_TASK] [--wait]" >&2
  exit 2
fi
spec=$(realpath "${args[0]}")
mkdir -p "${args[1]}"
out=$(realpath "${args[1]}")
shards=${args[2]}
cpus=${args[3]:-1}
pushsim=$(realpath "${PUSHSIM:-$root/build/bin/pushsim}")
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit-sweep: SHARDS must be a whole number >= 1, got '$shards'" >&2; exit 2; }
[ -x "$pushsim" ] || { echo "submit-sweep: no pushsim at $pushsim (build it, or set PUSHSIM)" >&2; exit 2; }

array=$(sbatch --parsable --array="0-$((shards - 1))" --cpus-per-task="$cpus" --chdir="$out" \
  --output="$out/slurm-%A_%a.out" "$here/sweep-shard.sbatch" "$spec" "$out" "$shards" "$pushsim")
array=${array%%;*}  # "id;cluster" on a federation
echo "submit-sweep: array job $array ($shards shards, $cpus CPUs each)"
merge_args=(--parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes --chdir="$out"
  --output="$out/slurm-merge-%j.out")
if [ ${#wait[@]} -gt 0 ]; then
  echo "submit-sweep: waiting for the merge"
  sbatch "${merge_args[@]}" --wait "$here/sweep-merge.sbatch" "$out" "$shards" "$pushsim"
  echo "submit-sweep: merged into $out/merged/results.csv"
else
  merge=$(sbatch "${merge_args[@]}" "$here/sweep-merge.sbatch" "$out" "$shards" "$pushsim")
  echo "submit-sweep: merge job ${merge%%;*} after it; results in $out/merged/results.csv"
fi
