#!/usr/bin/env bash
# A study as a Slurm job array: one array task per shard, then one job that
# merges them (docs/cluster.md). Submit from the repository's root:
#
#   sbatch --array=1-8 scripts/cluster/experiment.sbatch exp2 1000 1 /scratch/study
#   sbatch --dependency=afterok:<array job id> --wrap \
#     "build/hapticboard merge --out /scratch/study/merged /scratch/study/shard-*"
#
# Arguments: DESIGN SUBJECTS SEED OUT. Each task plays the participants i
# with (i - 1) mod N == task - 1 on the cores Slurm gave it; a task that was
# cut off (time limit, preemption) is run again with --resume and goes on at
# its first unplayed block.
#SBATCH --job-name=hapticboard-study
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=hapticboard-study-%A_%a.out
set -euo pipefail

design=${1:?design (exp1 or exp2)}
subjects=${2:?number of subjects}
seed=${3:?seed}
out=${4:?output folder}
index=${SLURM_ARRAY_TASK_ID:?run as a job array (sbatch --array=1-N)}
count=${SLURM_ARRAY_TASK_COUNT:?run as a job array (sbatch --array=1-N)}
jobs=${SLURM_CPUS_PER_TASK:-1}
bin=${HAPTICBOARD:-build/hapticboard}

shard="$out/shard-$index"
resume=()
[ -f "$shard/manifest.json" ] && resume=(--resume)
mkdir -p "$out"
"$bin" experiment --design "$design" --subjects "$subjects" --seed "$seed" \
  --shard "$index/$count" --jobs "$jobs" --out "$shard" "${resume[@]}"
