#!/usr/bin/env bash
# The one list of system packages pushsim needs (Debian 12 only). Idempotent: it installs
# only what is missing, and prints nothing when everything is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libbullet-dev libbullet-extras-dev      # Bullet 3.24, pkg-config bullet-float64
  libeigen3-dev
  liburdfdom-dev liburdfdom-headers-dev
  libyaml-cpp-dev libcli11-dev
  libassimp-dev libfcl-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  libimgui-dev libglfw3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libstb-dev ffmpeg
  xvfb xauth                              # the GUI smoke test
  parallel                                # sweeps: shards on the cores or hosts (GNU parallel)
  slurm-wlm munge                         # sweeps: shards as a Slurm job array (scripts/slurm/)
  clang-14 libclang-rt-14-dev             # scripts/fuzz.sh: libFuzzer, ASan, UBSan
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq >/dev/null
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
