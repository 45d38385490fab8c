#!/usr/bin/env bash
# The sanitizer stage (scripts/test.sh runs it after the suite):
#   address  ASan + UBSan over the unit tests: the tests labelled "unit" (control/, the
#            scenario and log loaders, the fuzz regression inputs), in build-asan/
#   thread   TSan over the threaded parts, in build-tsan/: the GUI's physics and tuner threads,
#            the frame pipeline's workers, the hand benchmark's pool, and the pushsim program's
#            parallel maxpush trials and sweep cases
#   scripts/sanitize.sh [address] [thread]     (no argument: both)
# Environment: PUSHSIM_WERROR as for the build; PUSHSIM_ASAN_DIR and PUSHSIM_TSAN_DIR override
# the build folders. A sanitizer report fails the stage (exit 1) and is printed whole.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
kinds=("$@")
[ ${#kinds[@]} -eq 0 ] && kinds=(address thread)
for k in "${kinds[@]}"; do
  case $k in address | thread) ;; *) echo "sanitize.sh: unknown stage '$k' (address, thread)" >&2; exit 2 ;; esac
done

"$root/scripts/install-deps.sh"
jobs=$(nproc)

# -O1 with line tables: a quarter of -O3's compile time and readable reports; asserts stay on
configure() {
  local dir=$1 kind=$2
  mkdir -p "$dir"
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DPUSHSIM_SANITIZE="$kind" \
    -DPUSHSIM_BUILD_BENCH=OFF -DPUSHSIM_WERROR="${PUSHSIM_WERROR:-OFF}" >"$dir/configure.log" 2>&1 || {
    cat "$dir/configure.log" >&2
    echo "sanitize.sh: cmake configure of $dir failed (log above)" >&2
    exit 1
  }
}

build() {
  local dir=$1
  shift
  echo "sanitize.sh: building $* in $dir"
  cmake --build "$dir" -j "$jobs" --target "$@" 2>&1 | grep -vE '^\[ *[0-9]+%\]|^(Consolidate|Scanning)' || true
  [ "${PIPESTATUS[0]}" -eq 0 ] || { echo "sanitize.sh: build in $dir failed" >&2; exit 1; }
}

address_stage() {
  local dir=${PUSHSIM_ASAN_DIR:-$root/build-asan}
  configure "$dir" address
  build "$dir" pushsim_unit_tests
  echo "sanitize.sh: ASan + UBSan over the unit tests"
  # the suppressions name leaks of the libraries we call, not ours (see the file)
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
    LSAN_OPTIONS=suppressions=$root/scripts/sanitizers/lsan.supp \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$dir" -L unit --output-on-failure -j "$jobs"
}

thread_stage() {
  local dir=${PUSHSIM_TSAN_DIR:-$root/build-tsan}
  configure "$dir" thread
  build "$dir" gui_tests engine_render_tests hand_test pushsim
  echo "sanitize.sh: TSan over the threaded parts"
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/scripts/sanitizers/tsan.supp"
  "$dir/tests/app/gui/gui_tests" --gtest_filter='PhysicsThread.*:ParamTuner.*:SimSession.*'
  "$dir/tests/engine/render/engine_render_tests" --gtest_filter='FramePipeline.*:EdgeAa.*'
  "$dir/tests/control/hand/hand_test" --gtest_filter='HandBenchmark.*'
  local tmp
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' RETURN
  # parallel bisection trials, and a sweep's cases on two threads (the LQR scenario also designs
  # its gain library on a pool)
  "$dir/bin/pushsim" maxpush "$root/scenarios/lqr_push_double_support.yaml" --dir x y --threads 2 \
    --start 0.3 --settle 0.6 --tolerance 4 --max-impulse 24 --out "$tmp/maxpush.csv" -q
  cat >"$tmp/spec.yaml" <<EOF
scenario: $root/scenarios/lqr_push_double_support.yaml
set:
  duration: 0.8
outputs: [fell, max_com_deviation]
axes:
  - key: push.direction
    values: [0, 90, 180, 270]
  - key: push.start
    values: [0.3]
EOF
  "$dir/bin/pushsim" sweep "$tmp/spec.yaml" --out "$tmp/sweep" --jobs 2 -q
  [ "$(wc -l <"$tmp/sweep/results.csv")" -eq 5 ] || { echo "sanitize.sh: the TSan sweep wrote no 4 rows" >&2; exit 1; }
}

for k in "${kinds[@]}"; do
  start=$(date +%s)
  "${k}_stage"
  echo "sanitize.sh: the $k stage passed in $(($(date +%s) - start)) s"
done
