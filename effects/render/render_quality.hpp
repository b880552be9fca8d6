#pragma once
// Final frames are drawn into a float target and leave it through bloom and the filmic
// tone map (hdr_frame.hpp); draft frames go straight into the 8-bit framebuffer, light
// clipped at 1, with no bloom: a quicker preview of the same motion.
namespace plume {

enum class RenderQuality { draft, final };

}  // namespace plume
