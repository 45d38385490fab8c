#!/usr/bin/env bash
# Shared by run.sh and test.sh: install missing packages, configure Release into build/,
# and build.
#   scripts/setup-build.sh [TARGET...]    (no target: everything, the tests and benchmarks too)
# Environment: PUSHSIM_WERROR=ON turns warnings into errors (CI sets it), PUSHSIM_BUILD_DIR
# overrides build/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PUSHSIM_BUILD_DIR:-$root/build}

"$root/scripts/install-deps.sh"

mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DPUSHSIM_WERROR="${PUSHSIM_WERROR:-OFF}" >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log" >&2
  echo "setup-build: cmake configure failed (log above)" >&2
  exit 1
}

args=(--build "$build" -j "$(nproc)")
what="everything (the tests and benchmarks too)"
if [ $# -gt 0 ]; then
  args+=(--target "$@")
  what="$*"
fi
echo "setup-build: building $what in $build; a first build takes minutes on a small machine" \
  "(the two programs about 6 min on 2 cores, everything about 13), later ones only what changed"
# the progress lines become one line that updates on a terminal, or a line per 10 % in a log;
# warnings and errors show whole. (A shell loop, not awk: Debian's mawk reads a pipe in
# blocks, so nothing would show until the build had written 4 KiB.)
progress() {
  local tty=$1 line pct next=0 dirty=0
  local re='^\[ *([0-9]+)%\] (Building|Linking|Built)'
  while IFS= read -r line; do
    if [[ $line =~ $re ]]; then
      pct=${BASH_REMATCH[1]}
      if [ "$tty" = 1 ]; then
        printf '\r%-100.100s' "$line"
        dirty=1
      elif [ "$pct" -ge "$next" ]; then
        echo "setup-build: $pct %"
        next=$((pct - pct % 10 + 10))
      fi
    elif [[ $line =~ ^(Consolidate|Scanning) ]]; then
      :
    else
      [ "$dirty" = 1 ] && { printf '\n'; dirty=0; }
      printf '%s\n' "$line"
    fi
  done
  [ "$dirty" = 1 ] && printf '\n'
  return 0
}
tty=0
[ -t 1 ] && tty=1
if ! cmake "${args[@]}" 2>&1 | progress "$tty"; then
  echo "setup-build: build failed" >&2
  exit 1
fi
echo "setup-build: built $what"
