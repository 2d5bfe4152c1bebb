#!/bin/bash
# The cost of one loading curve (README "Cost"): series A without RR (N = 1400, Phi_I = 0.36,
# mu = 0.5, kappa = 1e5: preset paper), method 2 to its P* = 0.01 restart, then
# in.consolidation from it, P* 0.01 -> 100 at 3 steps per decade.  Run from an empty folder:
#   nohup bash $COHESIVE_DISK_ROOT/studies/consolidation/scripts/cost_curve.sh > cost.log 2>&1 &
set -e
: "${COHESIVE_DISK_ROOT:?source build/env.sh}"
N=${N:-1400}
SEED=${SEED:-1}
PATH_P="0.01 0.0215 0.0464 0.1 0.215 0.464 1 2.15 4.64 10 21.5 46.4 100"
/usr/bin/python3 "$COHESIVE_DISK_ROOT/examples/common/make_istate.py" --n "$N" --phi 0.36 \
    --seed "$SEED" --v0 9.48 --out is.data
date -u +"START method2 %FT%TZ"
"$LMP" -in "$COHESIVE_DISK_ROOT/examples/method2/in.method2" -var data is.data -var out out/m2A \
    -var out_dir out -var preset paper -var mur 0 -var settle_damping 1.0 -var require_eq 1 \
    -log log.method2 -screen none
date -u +"START path %FT%TZ"
"$LMP" -in "$COHESIVE_DISK_ROOT/examples/consolidation/in.consolidation" \
    -var restart out/m2A_p001.restart -var out out/path -var preset paper -var mur 0 \
    -var settle_damping 1.0 -var path "$PATH_P" -log log.path -screen none
date -u +"END %FT%TZ"
