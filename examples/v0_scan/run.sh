#!/usr/bin/env bash
# Method 2 with rolling resistance for V0/V* = 0.095, 0.95, 9.5, 95 (paper fig. z-v0, table
# momfv), and the two extreme variants: frictionless cohesive (mu = mu_r = 0) and large RR
# (mu_r = 0.5 a).  The V0 cases run under series A's conditions (PROTOCOL=A, the default: one
# kappa throughout, KAPPA=1e4 here, the paper's 1e5 with KAPPA=1e5), as the paper varies V0
# around its most used value; PROTOCOL=B gives them series B's soft aggregation (kappa = 1e2
# while aggregating, then ramped to 1e4).  The extreme variants use series B's protocol.
#
#   bash examples/v0_scan/run.sh [OUT_DIR]      N=400 PHI_I=0.36 SEED=1 MAX_STEPS=300000 JOBS=2
#                                               PROTOCOL=A KAPPA=1e4
#
# Writes OUT_DIR/<case>_{agg,p0,p001}.{atoms,contacts}, <case>.log and a table of
# cd-forces numbers (z, z+, z-, z0, <N+>, <N->) per case and stage in OUT_DIR/summary.txt,
# with each stage's eq (1: the criterion held) and a flag: a stage that ended at its cap
# without equilibrium is "NOT EQUILIBRATED"; a case whose aggregation reached its cap with
# several aggregates stops there, as the flagship does (in.method2's stop_unaggregated, exit
# status 3), and its row says "STOPPED: K aggregates".  The last line counts the flagged
# stages; exit status 0 once every case ran (flagged or not), non-zero on a failure.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../common/preamble.sh"   # HERE ROOT PY OUT, env.sh
N="${N:-400}" PHI_I="${PHI_I:-0.36}" SEED="${SEED:-1}" MAX_STEPS="${MAX_STEPS:-300000}" JOBS="${JOBS:-2}"
PROTOCOL="${PROTOCOL:-A}" KAPPA="${KAPPA:-1e4}"
case "${PROTOCOL}" in
  A) V0_KAPPA="${KAPPA} ${KAPPA}" ;;   # kappa and kappa_agg
  B) V0_KAPPA="1e4 1e2" ;;
  *) echo "run.sh: PROTOCOL must be A or B, got '${PROTOCOL}'" >&2; exit 2 ;;
esac
echo "V0 scan: N=${N} Phi_I=${PHI_I} seed=${SEED} protocol ${PROTOCOL}; output in ${OUT}"

run_case() {  # name v0 mu mur phi kappa kappa_agg
  local name=$1 v0=$2 mu=$3 mur=$4 phi=$5 kappa=$6 kappa_agg=$7
  "${PY}" "${ROOT}/examples/common/make_istate.py" --n "${N}" --phi "${phi}" --seed "${SEED}" \
    --v0 "${v0}" --out "${OUT}/${name}.data" > /dev/null
  (cd "${OUT}" && "${LMP}" -in "${ROOT}/examples/method2/in.method2" -log "${name}.log" -screen none \
    -var data "${name}.data" -var out "${name}" -var kappa "${kappa}" -var kappa_agg "${kappa_agg}" \
    -var ramp_time 50 -var mu "${mu}" -var mur "${mur}" -var max_steps "${MAX_STEPS}" \
    -var agg_max_steps "${MAX_STEPS}" -var settle_damping 1.0 -var settle_steps 100000 \
    -var stop_unaggregated 1) || [ $? -eq 3 ]   # 3: stopped with several aggregates, flagged below
  grep -E '^(EQUILIBRIUM|STOP)' "${OUT}/${name}.log" | sed "s/^/${name}: /"
}
cases=("v0_0.095 0.095 0.5 0.005 ${PHI_I} ${V0_KAPPA}" "v0_0.95 0.95 0.5 0.005 ${PHI_I} ${V0_KAPPA}"
       "v0_9.5 9.5 0.5 0.005 ${PHI_I} ${V0_KAPPA}" "v0_95 95 0.5 0.005 ${PHI_I} ${V0_KAPPA}"
       "frictionless 9.48 0 0 0.26 1e4 1e2" "large_rr 9.48 0.5 0.5 0.26 1e4 1e2")
running=0
for c in "${cases[@]}"; do
  run_case ${c} &
  running=$((running + 1))
  if [ "${running}" -ge "${JOBS}" ]; then wait -n; running=$((running - 1)); fi
done
wait

flagged=0
{
  printf "%-14s %-5s %7s %6s %6s %6s %6s %8s %8s %3s  %s\n" case stage phi z z+ z- z0 "<N+>" \
    "<N->" eq flag
  for c in "${cases[@]}"; do
    name=${c%% *}
    log="${OUT}/${name}.log"
    aggregates=$(awk '$1 == "EQUILIBRIUM" && $2 == "AGGREGATE" {n = $13} END {print n + 0}' "${log}")
    if grep -q '^STOP: the aggregation stage' "${log}"; then
      printf "%-14s %-5s %s\n" "${name}" agg "STOPPED: ${aggregates} aggregates at the aggregation cap (MAX_STEPS=${MAX_STEPS}): no later stage (method 2 goes on from one aggregate)"
      flagged=$((flagged + 1))
      continue
    fi
    for s in p0 p001; do
      [ -f "${OUT}/${name}_${s}.contacts" ] || continue
      stage=$(echo "${s}" | tr a-z A-Z)
      eq=$(awk -v s="${stage}" '$1 == "EQUILIBRIUM" && $2 == s {e = $11} END {print e}' "${log}")
      flag=""
      if [ "${eq}" != 1 ]; then flag="NOT EQUILIBRATED (stage cap reached)"; flagged=$((flagged + 1)); fi
      cd-forces --atoms "${OUT}/${name}_${s}.atoms" --contacts "${OUT}/${name}_${s}.contacts" \
        --json "${OUT}/${name}_${s}_forces.json" > /dev/null
      "${PY}" -c "import json,sys; f=json.load(open(sys.argv[1])); print('%-14s %-5s %7.4f %6.3f %6.3f %6.3f %6.3f %8.4f %8.4f %3s  %s' % (sys.argv[2], sys.argv[3], f['phi'], f['z'], f['z_plus'], f['z_minus'], f['z_zero'], f['N_plus_mean'], f['N_minus_mean'], sys.argv[4], sys.argv[5]))" \
        "${OUT}/${name}_${s}_forces.json" "${name}" "${s}" "${eq}" "${flag}"
    done
  done
  echo "flagged stages: ${flagged} (STOPPED or NOT EQUILIBRATED: not the paper's equilibrated states)"
} | tee "${OUT}/summary.txt"
