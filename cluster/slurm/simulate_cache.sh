#!/usr/bin/env bash
# The farm's first job: simulates the scene once into OUT/cache, a binary PLY file per
# effect per frame (what the render chunks draw from, and what Blender imports), with a
# checkpoint every PLUME_FARM_CHECKPOINT_EVERY steps (default 240) in OUT/simulate.ckpt,
# written at once on SIGTERM too (status 4). A requeued try resumes from the checkpoint:
# the frames already cached are kept, the rest written as one run would write them.
#   simulate_cache.sh PLUME SCENE OUT THREADS
set -euo pipefail
plume=$1 scene=$2 out=$3 threads=$4
checkpoint=$out/simulate.ckpt
resume=()
if [ -e "$checkpoint" ]; then resume=(--resume "$checkpoint"); fi
exec "$plume" simulate "$scene" --threads "$threads" --cache "$out/cache" --cache-format ply \
  --checkpoint "$checkpoint" --checkpoint-every "${PLUME_FARM_CHECKPOINT_EVERY:-240}" "${resume[@]}"
