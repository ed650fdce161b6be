#!/bin/bash
# A Slurm job array that meshes one manifest on 16 nodes with no coordination: task I runs
# jobs I, I+16, I+32, ... of the manifest. Resubmitting after a failure or a time-out does only
# the jobs whose output is missing. Each task writes manifest.shard-I-of-16.summary.json.
#
#   sbatch scripts/slurm_batch.sh manifest.csv
#SBATCH --job-name=vdbmesh
#SBATCH --array=1-16
#SBATCH --cpus-per-task=8
#SBATCH --mem=32G
#SBATCH --time=04:00:00
set -euo pipefail
manifest=${1:?usage: sbatch slurm_batch.sh MANIFEST}
# Two jobs at a time, four threads each; exit 8 (a job failed) marks the task failed in sacct.
vdbmesh batch "$manifest" --jobs 2 --threads "${SLURM_CPUS_PER_TASK:-8}" \
    --shard "${SLURM_ARRAY_TASK_ID:-1}/${SLURM_ARRAY_TASK_COUNT:-1}"
