#!/usr/bin/env bash
# Plume as a game gets it: installs an already-built build folder into a temporary prefix,
# builds tests/consumer against it with find_package(Plume), and checks that
#   - the consumer's World state hash equals `plume simulate SCENE --steps N --hash`;
#   - the consumer, linking Plume::engine alone, links no OSMesa (libpng and OpenVDB it
#     does: the engine reads height-field colliders from grey PNGs, SDF colliders from .vdb);
#   - a second program, linking Plume::render (COMPONENTS render), draws a frame to a PNG.
#   tests/consumer/check.sh [BUILD_DIR]     (default build/; .ci/run runs it after the tests)
# Only the consumer is compiled; the prefix is removed afterwards.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
# Fireworks: rockets, death bursts into sparks and collisions, so the hash covers the
# sub-emitters too; 300 steps take well under a second.
scene=$root/scenes/fireworks.json
steps=300

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$root/tests/consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" -j"${PLUME_JOBS:-$(nproc)}"

# Two threads in the consumer, the scene's own count in the CLI: the hash must not care.
consumer=$("$work/build/plume_consumer" "$scene" "$steps" 2)
cli=$("$build/plume" simulate "$scene" --steps "$steps" --hash)
echo "consumer: $consumer"
echo "plume:    $cli"
if [ "$consumer" != "$cli" ]; then
  echo "consumer: the installed engine's hash differs from the CLI's" >&2
  exit 1
fi
if ldd "$work/build/plume_consumer" | grep -Ei 'osmesa'; then
  echo "consumer: Plume::engine pulled in the renderer's libraries" >&2
  exit 1
fi
# Plume::render through the package: a frame of the same scene as a 320x180 PNG.
"$work/build/plume_consumer_clip" "$scene" "$steps" "$work/frame.png"
if [ "$(head -c 8 "$work/frame.png" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
  echo "consumer: Plume::render wrote no PNG" >&2
  exit 1
fi
