#!/usr/bin/env bash
# The render farm recipe (cluster/slurm/render_farm.sh) on a one-node Slurm cluster started
# here (tests/cluster/local_slurm.sh):
#   1. a farm render of a small scene in chunks, drawn from the simulate job's cache, has
#      exactly the frames of a single-machine render, byte for byte, and an MP4 of every frame;
#   2. a chunk that meets a fault (status 1, once) is requeued and the clip still completes;
#   3. bad input is not retried: a scene that does not load stops the farm before anything
#      is queued, and a chunk that exits 2 fails at once and cancels the encode.
#   tests/cluster/slurm_farm_test.sh [BUILD_DIR]     (default build; needs build/plume)
# Installs Debian's slurm-wlm and munge when they are missing; needs root.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(realpath "${1:-$root/build}")
plume=$build/plume
[ -x "$plume" ] || { echo "slurm farm test: no $plume (build first)" >&2; exit 1; }
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

scratch=$(mktemp -d /tmp/plume-slurm-test.XXXXXX)
# shellcheck source=tests/cluster/local_slurm.sh
source "$root/tests/cluster/local_slurm.sh"
cleanup() {
  local status=$?
  local_slurm_stop
  if [ "$status" -ne 0 ]; then
    echo "slurm farm test: failed; logs follow" >&2
    tail -n 30 "$scratch"/*/logs/*.log "$scratch"/cluster/log/*.log 2>/dev/null >&2 || true
  fi
  rm -rf "$scratch"
}
trap cleanup EXIT
local_slurm_start "$scratch/cluster"

fail() { echo "slurm farm test: FAILED: $*" >&2; exit 1; }

# Waits until every one of the given jobs (array tasks included) has ended. squeue lists
# ended jobs too for a while (MinJobAge), in a final state.
# Slurm holds a requeued job back for a couple of minutes (its begin time), which a farm
# wants and a test need not wait for: such jobs are started at once.
wait_for_jobs() {
  local ids=$1 waited=0 held
  while squeue -h -j "$ids" -o '%T' 2>/dev/null |
    grep -qvE '^(COMPLETED|FAILED|CANCELLED|TIMEOUT|OUT_OF_MEMORY|NODE_FAIL|BOOT_FAIL|DEADLINE|PREEMPTED)$'; do
    for held in $(squeue -h -j "$ids" -t PENDING -o '%i %r' 2>/dev/null | awk '$2 == "BeginTime" { print $1 }'); do
      scontrol update jobid="$held" StartTime=now || true
    done
    waited=$((waited + 1))
    [ "$waited" -le 300 ] || fail "jobs $ids still queued after 300 s: $(squeue -j "$ids")"
    sleep 1
  done
}

# A small fire, 0.5 s at 30 fps: 15 frames, rendered in chunks of 4 (the last one 3).
cat >"$scratch/fire.json" <<'JSON'
{"duration": 0.5, "fps": 30, "dt": 0.008333333333333333, "seed": 7,
 "camera": {"eye": [0, 1, 4], "target": [0, 0.6, 0]},
 "effects": [{"type": "fire", "rate": 300}]}
JSON
size="--size 96x54"
"$plume" render "$scratch/fire.json" --out "$scratch/single" $size --threads 1 >/dev/null

farm() {  # farm NAME [environment...]: submits the farm, waits, and echoes the job ids
  local name=$1
  shift
  env PLUME="${PLUME:-$plume}" PLUME_RENDER_OPTIONS="${PLUME_RENDER_OPTIONS:-$size}" PLUME_FARM_THREADS=1 \
    "$root/cluster/slurm/render_farm.sh" "$scratch/fire.json" "$scratch/$name" 4 >"$scratch/$name.submitted"
  local ids
  ids=$(awk '$1 == "check" || $1 == "render" || $1 == "encode" { print $2 }' "$scratch/$name.submitted" | paste -sd,)
  wait_for_jobs "$ids"
}

same_frames_as_single() {
  local name=$1 frame
  [ "$(ls "$scratch/$name/frames" | wc -l)" -eq 15 ] || fail "$name: $(ls "$scratch/$name/frames" | wc -l) frames, not 15"
  for frame in "$scratch"/single/frame_*.png; do
    cmp -s "$frame" "$scratch/$name/frames/$(basename "$frame")" || fail "$name: $(basename "$frame") differs"
  done
  local counted
  counted=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
    "$scratch/$name/clip.mp4") || fail "$name: no readable clip.mp4"
  [ "$counted" -eq 15 ] || fail "$name: clip.mp4 has $counted frames, not 15"
}

echo "slurm farm test ($SECONDS s): a clip in four chunks"
farm clean
grep -q "15 frames at 30 fps in 4 tasks of 4" "$scratch/clean.submitted" || fail "$(cat "$scratch/clean.submitted")"
same_frames_as_single clean
[ -n "$(ls "$scratch/clean/cache")" ] || fail "the check job wrote no particle cache"
for log in "$scratch"/clean/logs/render-*.log; do
  grep -q "^cache      .*clean/cache" "$log" || fail "$(basename "$log"): the chunk did not draw from the cache"
done

echo "slurm farm test ($SECONDS s): a fault in one chunk is retried"
cat >"$scratch/faulty_plume.sh" <<SH
#!/usr/bin/env bash
# plume, except that the chunk of frames 4-7 fails once with a fault (status 1).
if [[ " \$* " == *" --frame-range 4-7 "* ]] && [ ! -e "$scratch/fault-met" ]; then
  touch "$scratch/fault-met"
  exit 1
fi
exec "$plume" "\$@"
SH
chmod +x "$scratch/faulty_plume.sh"
PLUME="$scratch/faulty_plume.sh" farm retried
[ -e "$scratch/fault-met" ] || fail "the fault was never met"
grep -q "status 1, requeued" "$scratch/retried/logs/render-1.log" || fail "chunk 1 was not requeued"
same_frames_as_single retried

echo "slurm farm test ($SECONDS s): bad input is not retried"
echo '{"effects": [{"type": "fire", "rate": -5}]}' >"$scratch/bad.json"
status=0
PLUME="$plume" "$root/cluster/slurm/render_farm.sh" "$scratch/bad.json" "$scratch/bad" 4 \
  >/dev/null 2>"$scratch/bad.err" || status=$?
[ "$status" -eq 2 ] || fail "a bad scene gave status $status, not 2"
grep -q "/effects/0/rate" "$scratch/bad.err" || fail "no JSON path in: $(cat "$scratch/bad.err")"
PLUME_RENDER_OPTIONS="--size 0x54" farm refused
grep -q "bad input (status 2), not retried" "$scratch/refused/logs/render-0.log" || fail "chunk 0 was retried"
[ ! -e "$scratch/refused/clip.mp4" ] || fail "a clip was encoded from failed chunks"
[ -z "$(find "$scratch/refused" -name 'frame_*.png')" ] || fail "failed chunks left frames"
echo "slurm farm test ($SECONDS s): passed"
