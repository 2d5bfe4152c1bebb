#!/usr/bin/env bash
# Set up cohesive-disk on a Debian 12 machine: system packages, LAMMPS 4 Feb 2025 (cached
# outside the repository), the plugin and the post-processors in build/, then run the
# flagship example.
#   tools/setup.sh               everything, then the flagship example
#   tools/setup.sh --build-only  everything but the example
# With your own LAMMPS: LAMMPS_SOURCE_DIR=<source tree> LAMMPS_ROOT=<build or install> tools/setup.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
run_example=1
[[ "${1:-}" == "--build-only" ]] && run_example=0
log() { printf '[setup] %s\n' "$*" >&2; }

packages=(cmake g++ make pkg-config xz-utils ca-certificates openmpi-bin libopenmpi-dev
  libfftw3-dev libeigen3-dev libspectra-dev libsuitesparse-dev nlohmann-json3-dev libgtest-dev
  python3-numpy python3-scipy python3-matplotlib python3-pytest python3-sphinx
  python3-myst-parser furo snakemake)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  log "installing ${missing[*]}"
  sudo_cmd=(); [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >&2
fi

eval "$("$root/tools/lammps.sh")"
log "LAMMPS source $LAMMPS_SOURCE_DIR, build $LAMMPS_ROOT"

build=${COHESIVE_DISK_BUILD:-$root/build}
cmake -S "$root" -B "$build" -D LAMMPS_SOURCE_DIR="$LAMMPS_SOURCE_DIR" \
  -D LAMMPS_ROOT="$LAMMPS_ROOT" -D CMAKE_BUILD_TYPE=Release >&2
cmake --build "$build" -j"$(nproc)" >&2
log "built; 'source $build/env.sh' sets LMP, COHESIVE_DISK_PLUGIN, PATH and PYTHONPATH"

if ((run_example)); then
  source "$build/env.sh"
  bash "$root/examples/flagship/run.sh"
fi
