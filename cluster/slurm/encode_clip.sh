#!/usr/bin/env bash
# The farm's last job: gathers every chunk's frames into OUT/frames (renames, on one file
# system) and encodes them into OUT/clip.mp4 with ffmpeg, as `plume render --video` does.
#   encode_clip.sh OUT FRAMES FPS
set -euo pipefail
out=$1 frames=$2 fps=$3
digits=${#frames}
[ "$digits" -ge 4 ] || digits=4
mkdir -p "$out/frames"
find "$out/chunks" -name 'frame_*.png' -exec mv -t "$out/frames" {} +
found=$(find "$out/frames" -name 'frame_*.png' | wc -l)
if [ "$found" -ne "$frames" ]; then
  echo "encode_clip.sh: $found frames in $out/frames, expected $frames" >&2
  exit 1
fi
# Written beside its name and renamed, so OUT/clip.mp4 is always a whole clip.
ffmpeg -loglevel error -y -framerate "$fps" -start_number 0 -i "$out/frames/frame_%0${digits}d.png" \
  -frames:v "$frames" -c:v libx264 -preset veryfast -pix_fmt yuv420p -f mp4 "$out/clip.mp4.partial"
mv "$out/clip.mp4.partial" "$out/clip.mp4"
