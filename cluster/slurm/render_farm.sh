#!/usr/bin/env bash
# Renders a Plume scene on a Slurm cluster the way a render farm does: simulate once, render
# chunks of frames in parallel, encode the clip.
#   cluster/slurm/render_farm.sh SCENE OUT [FRAMES_PER_TASK]
# submits three jobs and prints their ids:
#   plume-check   validates the scene (bad input stops the farm before any frame), learns
#                 the clip's length from `plume check`, and simulates the scene once into
#                 a PLY particle cache, OUT/cache, checkpointed so that a requeued try
#                 resumes (simulate_cache.sh);
#   plume-render  a job array, task i rendering frames i*K .. i*K+K-1 (SLURM_ARRAY_TASK_ID)
#                 from that cache with `plume render --from-cache --frame-range`
#                 (render_chunk.sh), simulating nothing: each frame has the bytes it has in
#                 a single-machine render;
#   plume-encode  once every task is done, the frames gathered into OUT/frames and encoded
#                 into OUT/clip.mp4 with ffmpeg (encode_clip.sh).
# Each runs through farm_task.sh: bad input (status 2) is not retried, faults are
# requeued. A job that fails cancels those after it (--kill-on-invalid-dep).
# The program and the cluster's settings come from the environment:
#   PLUME                  the plume program (default: plume on PATH)
#   PLUME_RENDER_OPTIONS   options for every chunk, e.g. "--size 1280x720"
#   PLUME_FARM_THREADS     CPUs per task (default 2)
#   PLUME_FARM_RETRIES     requeues per job after a fault (default 2)
#   PLUME_FARM_CHECKPOINT_EVERY  steps between the simulation's checkpoints (default 240)
#   PLUME_SBATCH_OPTIONS   options for every sbatch, e.g. "--partition=render --account=fx"
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: render_farm.sh SCENE OUT [FRAMES_PER_TASK]" >&2
  exit 2
fi
scene=$(realpath "$1")
out=$(realpath -m "$2")
chunk=${3:-30}
plume=$(command -v "${PLUME:-plume}") || { echo "render_farm.sh: no plume program (set PLUME)" >&2; exit 2; }
threads=${PLUME_FARM_THREADS:-2}
read -r -a sbatch_options <<<"${PLUME_SBATCH_OPTIONS:-}"

# The clip's length is known before anything is queued, so the array has the right size;
# a scene that does not load stops here with plume's own message.
report=$("$plume" check "$scene") || exit 2
read -r frames fps < <(awk '$1 == "clip" { print $2, $5 }' <<<"$report")
if ! [[ "$chunk" =~ ^[1-9][0-9]*$ ]]; then echo "render_farm.sh: FRAMES_PER_TASK must be a positive integer" >&2; exit 2; fi
tasks=$(((frames + chunk - 1) / chunk))
mkdir -p "$out/logs"

submit() {
  sbatch --parsable --requeue --open-mode=append --kill-on-invalid-dep=yes --cpus-per-task="$threads" \
    "${sbatch_options[@]}" "$@"
}
export PLUME_FARM_RETRIES=${PLUME_FARM_RETRIES:-2}

check=$(submit --job-name=plume-check --output="$out/logs/check.log" --wrap \
  "'$here/farm_task.sh' '$here/simulate_cache.sh' '$plume' '$scene' '$out' $threads")

render=$(submit --job-name=plume-render --dependency=afterok:"$check" --array=0-$((tasks - 1)) \
  --output="$out/logs/render-%a.log" \
  --wrap "'$here/farm_task.sh' '$here/render_chunk.sh' '$plume' '$scene' '$out' $chunk $frames $threads ${PLUME_RENDER_OPTIONS:-}")

encode=$(submit --job-name=plume-encode --dependency=afterok:"$render" --output="$out/logs/encode.log" \
  --wrap "'$here/farm_task.sh' '$here/encode_clip.sh' '$out' $frames $fps")

echo "plume farm: $frames frames at $fps fps in $tasks tasks of $chunk"
echo "check $check"
echo "render $render"
echo "encode $encode"
