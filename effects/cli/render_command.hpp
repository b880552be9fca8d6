#pragma once
#include <cstdio>

#include "effects/cli/render_arguments.hpp"

namespace plume::cli {

// `plume render`: steps the scene (or the built-in showcase) frame by frame, draws each
// frame off-screen and writes it as out/frame_NNNN.png, feeds it to ffmpeg for --video and
// keeps a tile of it for --contact-sheet; reports progress and a summary on `out`.
// Every output is checked before any work: existing files are refused without --force
// (UsageError), as is a clip longer than kMaxRenderFrames; a missing ffmpeg is reported
// (RenderError), and an output folder that cannot be written (OutputError). The frames, the
// video and the contact sheet appear under their names only once the whole clip is done,
// so a run that fails leaves none of them half-made. Throws SceneError for a bad scene, and
// StopRequested between frames once a stop signal came (stop_request.hpp); outputs another
// run is writing are refused (OutputError), and debris of dead runs removed first.
void render(const RenderOptions& options, std::FILE* out);

}  // namespace plume::cli
