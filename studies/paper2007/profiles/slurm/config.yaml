# Snakemake 7.21 profile: every job of the workflow submitted to Slurm with sbatch.
#   snakemake -s studies/paper2007/Snakefile --profile studies/paper2007/profiles/slurm
# A job asks for its threads as CPUs (a sample's MPI ranks: --config nprocs=N) and for its
# resources.runtime in minutes (default-resources below; rules may raise it).  The jobs run
# from the submitting folder, in the environment of build/env.sh sourced before snakemake.
cluster: "sbatch --job-name=paper2007-{rule} --ntasks=1 --cpus-per-task={threads} --time={resources.runtime} --output=slurm-%j-{rule}.out"
default-resources:
  - runtime=720
jobs: 50
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
