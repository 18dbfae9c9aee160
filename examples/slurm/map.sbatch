#!/bin/sh
#SBATCH --job-name=dragon-map
#SBATCH --array=1-16
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
# One shard of a design map per array task: `sbatch map.sbatch [MAP FLAGS...]`.
# Without flags it maps the minimum pitch over the turn radius and the board width.
# A task rerun alone (`sbatch --array=5 --export=ALL,SHARDS=16 map.sbatch ...`) resumes
# from what its cancelled run wrote.
set -eu
[ "$#" -gt 0 ] || set -- --x turn.radius_m=3.5:5.5:0.05 \
  --y dragon.width_m=0.25:0.35:0.005 --z min-pitch.pitch_m --point-timeout 60
k=$SLURM_ARRAY_TASK_ID
n=${SHARDS:-$SLURM_ARRAY_TASK_COUNT}
part="shards/map-$k-of-$n.csv"
[ ! -f "$part" ] || set -- "$@" --resume "$part"
exec dragon map "$@" --shard "$k/$n" --out shards
