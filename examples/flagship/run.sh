#!/usr/bin/env bash
# Flagship example: a small method-2 packing (series-B protocol) from the I-state to P* = 0.01,
# with its analysis and pictures.  Works from any directory; takes a few minutes on 2 cores.
#
#   bash examples/flagship/run.sh [OUT_DIR]       (default: examples/flagship/out)
#   N=300 PHI_I=0.26 SEED=1 NP=1 MAX_STEPS=300000 bash examples/flagship/run.sh
#
# Stages (examples/method2/in.method2): Maxwell velocities V0 = 9.48 V*, aggregation in the
# fixed cell with kappa = 1e2 until one aggregate, the cell freed at P* = 0, K_N ramped to
# kappa = 1e4 in 100 T0 at P* = 0, then P* = 0.01 with the strain-rate cap 0.05/T0; each stage until the
# equilibrium criterion (or its step cap, then a damped settling stage: settle.lmp).
# Exit status: 0 when every stage ran and was analysed (a stage that did not meet the
# criterion is reported as such in the summary), non-zero on any failure.  When the
# aggregation stage reaches its cap with more than one aggregate the run stops there with a
# message and exit status 3 (what follows would not be method 2), unless
# ALLOW_SEVERAL_AGGREGATES=1 says to carry on.
set -euo pipefail

source "$(dirname "${BASH_SOURCE[0]}")/../common/preamble.sh"   # HERE ROOT PY OUT, env.sh
N="${N:-300}" PHI_I="${PHI_I:-0.26}" SEED="${SEED:-1}" NP="${NP:-1}"
MAX_STEPS="${MAX_STEPS:-300000}"
if [ "${ALLOW_SEVERAL_AGGREGATES:-0}" = 1 ]; then STOP_UNAGGREGATED=0; else STOP_UNAGGREGATED=1; fi
echo "flagship: N=${N} Phi_I=${PHI_I} seed=${SEED}, ${NP} rank(s); output in ${OUT}"
start=$(date +%s)

"${PY}" "${ROOT}/examples/common/make_istate.py" --n "${N}" --phi "${PHI_I}" --seed "${SEED}" \
  --v0 9.48 --out "${OUT}/istate.data"

LAUNCH=("${LMP}")
if [ "${NP}" -gt 1 ]; then LAUNCH=(mpirun -np "${NP}" "${LMP}"); fi
echo "LAMMPS: thermo columns = step time Phi z max|F|/F1 max|G|/(F1 a) |P-PI|/(F1/a) Ekin/(F1 a) eq [aggregates] Lx Ly"
cd "${OUT}"
status=0
"${LAUNCH[@]}" -in "${ROOT}/examples/method2/in.method2" -log "${OUT}/log.lammps" \
  -var data "${OUT}/istate.data" -var out "${OUT}/state" -var kappa 1e4 -var kappa_agg 1e2 \
  -var ramp_time 100 -var mu 0.5 -var mur 0 -var max_steps "${MAX_STEPS}" \
  -var agg_max_steps "${MAX_STEPS}" -var settle_damping 1.0 -var settle_steps 100000 \
  -var thermo_every 10000 -var stop_unaggregated "${STOP_UNAGGREGATED}" \
  | { grep --line-buffered -E '^ +[0-9]+ +[0-9.e+-]+ |^EQUILIBRIUM|^RAMP|^ERROR|^STOP' || true; } \
  || status=$?   # LAMMPS's exit status (pipefail; the filter never fails)
if [ "${status}" -eq 3 ] && grep -q '^STOP: the aggregation stage' "${OUT}/log.lammps"; then
  echo "flagship: stopped after the aggregation stage: it reached MAX_STEPS=${MAX_STEPS} with" \
       "$(awk '/^EQUILIBRIUM AGGREGATE/ {print $13}' "${OUT}/log.lammps") aggregates;" \
       "raise MAX_STEPS, or set ALLOW_SEVERAL_AGGREGATES=1 to carry on (state: ${OUT}/state_agg)" >&2
  exit 3
fi
if [ "${status}" -ne 0 ] || grep -q '^ERROR' "${OUT}/log.lammps" \
   || ! grep -q '^EQUILIBRIUM P001' "${OUT}/log.lammps"; then
  echo "flagship: LAMMPS failed, see ${OUT}/log.lammps" >&2
  exit 1
fi

echo "analysis: cd-forces, cd-rigidity, cd-structure on the states at P* = 0 and 0.01"
for s in p0 p001; do
  cd-forces --atoms "state_${s}.atoms" --contacts "state_${s}.contacts" \
    --json "forces_${s}.json" --csv-prefix "forces_${s}" > /dev/null
  cd-rigidity --atoms "state_${s}.atoms" --contacts "state_${s}.contacts" --model friction \
    --json "rigidity_${s}.json" > /dev/null
  cd-structure --atoms "state_${s}.atoms" --contacts "state_${s}.contacts" \
    --json "structure_${s}.json" --csv-prefix "structure_${s}" > /dev/null
done
"${PY}" "${HERE}/summary.py" "${OUT}" --seconds $(( $(date +%s) - start ))
