#!/bin/bash
# One method-2 sample per array task (seeds 1..4), N = 5600 on 4 MPI ranks (~1400 disks/rank).
#   sbatch --array=1-4 examples/batch/method2_array.slurm
# Edit the #SBATCH lines for your cluster (partition, account, time); COHESIVE_DISK_ROOT must
# point to a built checkout (build/env.sh).
#SBATCH --job-name=cd-method2
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=cd-method2-%A_%a.out
set -euo pipefail
ROOT="${COHESIVE_DISK_ROOT:-${SLURM_SUBMIT_DIR}}"
source "${ROOT}/build/env.sh"
SEED="${SLURM_ARRAY_TASK_ID:-1}"
N="${N:-5600}" PHI_I="${PHI_I:-0.36}" MUR="${MUR:-0.005}"
OUT="${SLURM_SUBMIT_DIR}/method2_N${N}_phi${PHI_I}_mur${MUR}/s${SEED}"
mkdir -p "${OUT}" && cd "${OUT}"
/usr/bin/python3 "${ROOT}/examples/common/make_istate.py" --n "${N}" --phi "${PHI_I}" \
  --seed "${SEED}" --v0 9.48 --out istate.data
# srun or mpirun, whichever your site uses for Open MPI / MPICH
mpirun -np "${SLURM_NTASKS}" "${LMP}" -in "${ROOT}/examples/method2/in.method2" -log log.lammps \
  -var data istate.data -var out state -var kappa "${KAPPA:-1e5}" -var mu 0.5 -var mur "${MUR}" \
  -var max_steps "${MAX_STEPS:-50000000}" -var agg_max_steps "${MAX_STEPS:-50000000}" \
  -var settle_damping "${SETTLE_DAMPING:-0}"
for s in agg p0 p001; do
  cd-forces --atoms "state_${s}.atoms" --contacts "state_${s}.contacts" --json "forces_${s}.json" > /dev/null
done
