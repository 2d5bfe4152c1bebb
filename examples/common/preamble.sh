# Sourced by the examples' run.sh scripts (with their own arguments): sets HERE (the example's
# folder), ROOT, the cohesive-disk environment (build/env.sh unless already sourced), PY (Python
# with numpy/matplotlib) and OUT (the output folder: $1 or HERE/out, created, absolute).
HERE="$(cd "$(dirname "${BASH_SOURCE[1]}")" && pwd)"
ROOT="$(cd "${HERE}/../.." && pwd)"
if [ -z "${LMP:-}" ]; then source "${ROOT}/build/env.sh"; fi
PY="${COHESIVE_DISK_PYTHON:-/usr/bin/python3}"
OUT="$(mkdir -p "${1:-${HERE}/out}" && cd "${1:-${HERE}/out}" && pwd)"
