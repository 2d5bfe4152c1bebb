#!/bin/bash
# Method 1, one single-rank LAMMPS per core: case sets of the paper study (studies/paper2007)
# on one node.  Its workflow runs a sample per core and resumes on resubmission.
#   sbatch examples/batch/method1_sweep.slurm            (SETS="method1,seriesB" to choose)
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
snakemake -s studies/paper2007/Snakefile --cores "${SLURM_CPUS_PER_TASK}" --rerun-incomplete \
  --config sets="${SETS:-method1,seriesB}"
snakemake -s studies/paper2007/Snakefile --cores "${SLURM_CPUS_PER_TASK}" report
