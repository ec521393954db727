#!/usr/bin/env bash
# One task of a Slurm job array: line SLURM_ARRAY_TASK_ID of a job list
# (experiments/scripts/jobs.sh submits it with sbatch --array=1-N).
#
#   sbatch --array=1-N slurm_array.sh LIST LOGDIR
#
#SBATCH --job-name=horse
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -u
list=$1 logdir=$2
line=$(sed -n "${SLURM_ARRAY_TASK_ID:?not a Slurm array task}p" "$list")
IFS=$'\t' read -r name target cmd <<<"$line"
# sbatch runs a copy of this script; SLURM_SUBMIT_DIR is the clone's top folder.
exec bash "${SLURM_SUBMIT_DIR:-.}/experiments/scripts/job.sh" "$logdir" "$name" "$target" "$cmd"
