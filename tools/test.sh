#!/usr/bin/env bash
# Run every test of cohesive-disk: builds what is missing (tools/setup.sh --build-only, a no-op
# when up to date), then the C++ unit tests (CTest) and the integration tests (pytest).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/tools/setup.sh" --build-only
build=${COHESIVE_DISK_BUILD:-$root/build}
source "$build/env.sh"
status=0
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" || status=1
"$COHESIVE_DISK_PYTHON" -m pytest "$root/tests" -q -p no:cacheprovider "$@" || status=1
exit $status
