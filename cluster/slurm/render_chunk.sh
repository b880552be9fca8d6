#!/usr/bin/env bash
# One task of the farm's render array: frames i*K .. i*K+K-1 of the clip, i from
# SLURM_ARRAY_TASK_ID (or JOB_COMPLETION_INDEX, a Kubernetes Indexed Job's), the last
# chunk stopping at the clip's end, into a folder of the
# task's own (OUT/chunks/i: renders never share an output folder), drawn from the check
# job's particle cache (OUT/cache, `plume render --from-cache`: nothing is simulated), each
# frame with the bytes it has in a single-machine render.
#   render_chunk.sh PLUME SCENE OUT FRAMES_PER_TASK FRAMES THREADS [RENDER OPTIONS...]
set -euo pipefail
plume=$1 scene=$2 out=$3 chunk=$4 frames=$5 threads=$6
shift 6
task=${SLURM_ARRAY_TASK_ID:-${JOB_COMPLETION_INDEX:?render_chunk.sh runs as a task of a job array}}
first=$((task * chunk))
last=$((first + chunk - 1))
if [ "$last" -ge "$frames" ]; then last=$((frames - 1)); fi
exec "$plume" render "$scene" --out "$out/chunks/$task" --frame-range "$first-$last" \
  --from-cache "$out/cache" --threads "$threads" --force "$@"
