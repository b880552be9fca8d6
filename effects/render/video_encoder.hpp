#pragma once
// An H.264 MP4 made by the ffmpeg program: frames go as raw RGB into its standard input
// and it encodes them (libx264, yuv420p, odd sizes padded by a pixel to even). The preset is
// veryfast: on the showcase's 1280x720 frames, x264's default (medium) spent 177 ms of CPU a
// frame, more than simulating and drawing together, veryfast 54 ms, for a file 1% larger.
//
// The frames travel over a socket pair rather than a pipe, so that an encoder that stops
// early is an error from send() (MSG_NOSIGNAL) instead of a SIGPIPE that kills the program.
#include <sys/types.h>

#include <filesystem>
#include <string>

#include "effects/render/image.hpp"

namespace plume {

class VideoEncoder {
 public:
  // Starts ffmpeg writing the MP4 to `output` (any name: the container is given, not
  // guessed from it). Throws RenderError when ffmpeg is not on PATH or cannot start.
  VideoEncoder(const std::filesystem::path& output, int width, int height, double fps);
  // Without finish(), stops the encoder and waits for it.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame of the encoder's size; throws RenderError when ffmpeg has stopped.
  void write(const Image& frame);
  // Ends the input and waits for ffmpeg; throws RenderError unless it succeeded.
  void finish();

 private:
  int width_;
  int height_;
  int socket_ = -1;
  pid_t pid_ = -1;
};

}  // namespace plume
