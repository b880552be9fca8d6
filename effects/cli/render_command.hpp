#pragma once
#include <cstdio>

#include "effects/cli/render_arguments.hpp"

namespace plume::cli {

// `plume render`: steps the scene (or the built-in showcase) frame by frame, draws each
// frame off-screen and writes it as out/frame_NNNN.png, feeds it to ffmpeg for --video and
// keeps a tile of it for --contact-sheet; reports progress and a summary on `out`.
// Every output is checked before any work: existing files are refused without --force
// (UsageError), a missing ffmpeg is reported (RenderError). Each file appears under its
// name only once complete. Throws SceneError for a bad scene, OutputError when writing fails.
void render(const RenderOptions& options, std::FILE* out);

}  // namespace plume::cli
