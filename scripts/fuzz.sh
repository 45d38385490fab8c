#!/usr/bin/env bash
# Fuzzes one input loader with libFuzzer for a while (docs/fuzzing.md).
#   scripts/fuzz.sh TARGET SECONDS [LIBFUZZER_OPTION...]
#     TARGET: scenario, urdf, push_csv, sweep_spec or robot_description; options are passed on
#     (-detect_leaks=0)
# Configures and builds the clang fuzz build in build-fuzz/ (PUSHSIM_FUZZ_BUILD_DIR overrides
# it) when needed, seeds the corpus from the shipped files, runs at the lowest priority, and
# ends with libFuzzer's executions per second and coverage. Findings (crash-*, timeout-*,
# oom-*, leak-*) go to build-fuzz/findings/TARGET/; each becomes a file under
# tests/data/fuzz_regressions/TARGET/ once fixed, which the normal test suite replays.
# Not part of scripts/test.sh.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_FUZZ_BUILD_DIR:-$root/build-fuzz}

usage() { echo "usage: scripts/fuzz.sh {scenario|urdf|push_csv|sweep_spec|robot_description} SECONDS [LIBFUZZER_OPTION...]" >&2; exit 2; }
[ $# -ge 2 ] || usage
target=$1 seconds=$2
shift 2
case $target in scenario|urdf|push_csv|sweep_spec|robot_description) ;; *) usage ;; esac
[[ $seconds =~ ^[1-9][0-9]*$ ]] || usage

"$root/scripts/install-deps.sh"
if [ ! -f "$build/CMakeCache.txt" ]; then
  mkdir -p "$build"
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DPUSHSIM_FUZZ=ON -DPUSHSIM_BUILD_TESTS=OFF -DPUSHSIM_BUILD_BENCH=OFF \
    -DPUSHSIM_WERROR="${PUSHSIM_WERROR:-OFF}" >"$build/configure.log" 2>&1 || {
    cat "$build/configure.log" >&2
    echo "fuzz: cmake configure failed (log above)" >&2
    exit 1
  }
else
  # again, so that a target added since the folder was made is known to make
  cmake "$build" >"$build/configure.log" 2>&1 || {
    cat "$build/configure.log" >&2
    echo "fuzz: cmake configure failed (log above)" >&2
    exit 1
  }
fi
echo "fuzz: building fuzz_$target in $build (a first build: about a minute; the scenario target" \
  "builds all of control/, half an hour on 2 busy cores)"
nice -n 19 cmake --build "$build" -j "$(nproc)" --target "fuzz_$target" >"$build/build.log" 2>&1 || {
  tail -50 "$build/build.log" >&2
  echo "fuzz: build failed (log: $build/build.log)" >&2
  exit 1
}

# the seeds: every shipped file of the kind, copied so that libFuzzer may add to the folder
corpus=$build/corpus/$target findings=$build/findings/$target
mkdir -p "$corpus" "$findings"
case $target in
  scenario) seeds=("$root"/scenarios/*.yaml) ;;
  urdf) mapfile -t seeds < <(find "$root/assets" -name '*.urdf') ;;
  push_csv) mapfile -t seeds < <(find "$root/scenarios" "$root/tests/data" -name '*.csv' 2>/dev/null) ;;
  sweep_spec) seeds=("$root"/sweeps/*.yaml) ;;
  robot_description) mapfile -t seeds < <(find "$root/assets" -name robot.yaml) ;;
esac
cp -n "${seeds[@]}" "$corpus/"
# the inputs found and fixed before are seeds too
regressions=$root/tests/data/fuzz_regressions/$target
[ -d "$regressions" ] && cp -n "$regressions"/* "$corpus/" 2>/dev/null || true
case $target in scenario|sweep_spec|robot_description) dict=$root/fuzz/dict/yaml.dict ;; *) dict=$root/fuzz/dict/$target.dict ;; esac
# urdfdom leaks on a URDF whose joints form a loop (its open_ regression input, docs/fuzzing.md):
# not ours to fix, and LeakSanitizer would stop every urdf run on that seed. Pass
# -detect_leaks=1 after the seconds to see it again
leaks=()
asan=${ASAN_OPTIONS:-}
if [ "$target" = urdf ]; then
  leaks=(-detect_leaks=0)
  asan=${ASAN_OPTIONS:-detect_leaks=0}  # and not at exit either
fi

echo "fuzz: $target for $seconds s, corpus $corpus, findings $findings"
log=$build/fuzz-$target.log
started=$build/fuzz-$target.started
touch "$started"
set +e
ASAN_OPTIONS=$asan nice -n 19 "$build/fuzz/fuzz_$target" "$corpus" -dict="$dict" -max_total_time="$seconds" \
  -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
  -artifact_prefix="$findings/" "${leaks[@]}" "$@" 2>&1 | tee "$log" | grep --line-buffered -E '^#[0-9]+[[:space:]]+(INITED|DONE|pulse)|ERROR|SUMMARY|Test unit written|^artifact_prefix'
rc=${PIPESTATUS[0]}
set -e
# the last status line has the coverage (cov: edges, ft: features), the final stats exec/s
last=$(grep -E '^#[0-9]+[[:space:]]' "$log" | tail -1)
echo "fuzz: $target: last status: $last"
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" | sed 's/^/fuzz: /'
# libFuzzer's -timeout is wall-clock time, and at nice 19 beside other work an input can wait
# that long for the CPU: a timeout is a finding only if it hangs again when replayed alone at
# normal priority. One that does not is moved to starved/ and does not fail the run. So is a
# slow-unit-* (libFuzzer's note of an input over 10 s, not a failure) that replays in time
starved=0
while IFS= read -r unit; do
  if ASAN_OPTIONS=$asan timeout 60 "$build/fuzz/fuzz_$target" "${leaks[@]}" -timeout=10 "$unit" >/dev/null 2>&1; then
    mkdir -p "$findings/starved"
    mv "$unit" "$findings/starved/"
    starved=$((starved + 1))
    echo "fuzz: $(basename "$unit") replays within 10 s alone: the run was starved of CPU, not slow (moved to $findings/starved/)"
  fi
done < <(find "$findings" -maxdepth 1 -type f \( -name 'timeout-*' -o -name 'slow-unit-*' \) -newer "$started")
findings_n=$(find "$findings" -maxdepth 1 -type f -newer "$started" | wc -l)
echo "fuzz: $findings_n new finding(s) in $findings (log: $log)"
if [ "$rc" -ne 0 ] && [ "$findings_n" -eq 0 ] && [ "$starved" -gt 0 ]; then
  echo "fuzz: the run stopped at a starved timeout before SECONDS: run it again (the corpus is kept), or pass -timeout=N"
fi
exit "$rc"
