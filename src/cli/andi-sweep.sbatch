#!/bin/bash
# One Slurm array task of an `andi sweep` (dsn~sweep-runs~1). Submit N tasks, then merge:
#   sbatch --wait --array=0-3 src/cli/andi-sweep.sbatch build/release/andi spec/sweeps/sim1-clearance.json out/clearance
#   build/release/andi sweep merge out/clearance.shard-{0,1,2,3} --out out/clearance
# Task K of N runs the cases with index % N == K (andi reads SLURM_ARRAY_TASK_ID and
# SLURM_ARRAY_TASK_COUNT) into PREFIX.shard-K.csv/.jsonl; the merge gives exactly the bytes of an
# unsharded run. A task that is requeued resumes where its files end.
#SBATCH --job-name=andi-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=andi-sweep-%A_%a.log
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: sbatch --array=0-(N-1) andi-sweep.sbatch ANDI SWEEP_FILE OUT_PREFIX" >&2
  exit 2
fi
exec "$1" sweep run "$2" --out "$3" --threads "${SLURM_CPUS_PER_TASK:-1}"
