#!/usr/bin/env bash
# Builds oneTBB instrumented for ThreadSanitizer into DIR/install (cmake/sanitize.sh thread
# uses it):   cmake/tsan_tbb.sh DIR
# TSan sees only the synchronisation of instrumented code. Debian's libtbb is not, so every
# hand-over between TBB's threads (a task started, a parallel_for joined) is invisible to it
# and each looks like a race. The source is Debian's own for the installed libtbb-dev,
# fetched with apt-get through a private source list (the system's apt set-up is left as
# it is), so headers and library stay those Plume is built against. Run again, it does
# nothing.
set -euo pipefail
dir=$(mkdir -p "$1" && cd "$1" && pwd)
[ -f "$dir/install/lib/cmake/TBB/TBBConfig.cmake" ] && exit 0

version=$(dpkg-query -W -f='${source:Version}' libtbb-dev)
apt="$dir/apt"
mkdir -p "$apt/parts" "$apt/lists/partial" "$apt/cache/archives/partial" "$dir/source"
# Deb-src lines for the suites the system installs from.
for list in /etc/apt/sources.list.d/*.sources; do
  [ -f "$list" ] && sed -e 's/^Types: deb$/Types: deb-src/' "$list" >"$apt/parts/$(basename "$list")"
done
for list in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -f "$list" ] && sed -n -e 's/^deb /deb-src /p' "$list" >"$apt/parts/$(basename "$list" .list).list"
done
options=(-o Dir::Etc::SourceList=/dev/null -o Dir::Etc::SourceParts="$apt/parts"
         -o Dir::State::Lists="$apt/lists" -o Dir::Cache="$apt/cache" -o APT::Sandbox::User=root)
apt-get "${options[@]}" update -qq
(cd "$dir/source" && apt-get "${options[@]}" source --download-only -qq "onetbb=$version")
tar -xf "$dir"/source/onetbb_*.orig.tar.* -C "$dir/source"
source_dir=$(find "$dir/source" -maxdepth 1 -type d -name 'oneTBB-*' | head -n 1)

cmake -S "$source_dir" -B "$dir/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_INSTALL_PREFIX="$dir/install" \
  -DTBB_SANITIZE=thread -DTBB_TEST=OFF -DTBB_STRICT=OFF -DTBBMALLOC_BUILD=OFF -DTBB_ENABLE_IPO=OFF >/dev/null
cmake --build "$dir/build" -j"${PLUME_JOBS:-$(nproc)}" --target tbb
cmake --install "$dir/build" >/dev/null
