#!/bin/bash
# Method 1, one single-rank LAMMPS per core: the whole sweep of examples/reproduction (or any
# case set) on one node.  The driver runs --jobs samples at once and resumes on resubmission.
#   sbatch examples/batch/method1_sweep.slurm            (SETS="method1 seriesB" to choose)
#SBATCH --job-name=cd-reproduction
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=16
#SBATCH --time=12:00:00
#SBATCH --output=cd-reproduction-%j.out
set -euo pipefail
ROOT="${COHESIVE_DISK_ROOT:-${SLURM_SUBMIT_DIR}}"
source "${ROOT}/build/env.sh"
cd "${ROOT}"
/usr/bin/python3 examples/reproduction/driver.py run ${SETS:-method1 seriesB} \
  --jobs "${SLURM_CPUS_PER_TASK}" --budget-min $(( ${SLURM_TIME_MIN:-700} - 60 ))
/usr/bin/python3 examples/reproduction/driver.py report
