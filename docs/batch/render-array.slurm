#!/bin/bash
# A Slurm array job: 8 shards of one dataset render, at most 4 running at once. Each task renders
# its share (--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT) into the shared folder.
#   sbatch docs/batch/render-array.slurm
#SBATCH --job-name=windshield-rain-render
#SBATCH --array=0-7%4
#SBATCH --cpus-per-task=2
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=logs/render-%A_%a.out
#SBATCH --error=logs/render-%A_%a.err

set -euo pipefail
: "${DATA:=$PWD/data}"
# the project checked out and installed (npm ci) on the shared file system, Chromium on the nodes
export CHROMIUM_PATH="${CHROMIUM_PATH:-/usr/bin/chromium}"
npx tsx scripts/render.ts \
  --input "$DATA/in" --out "$DATA/out" \
  --preset highway-heavy-rain --seed 7 \
  --camera-model dashcam --size 1280x720 \
  --ground-truth --output-images --format none \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"
