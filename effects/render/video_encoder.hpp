#pragma once
// An H.264 MP4 made by the ffmpeg program: frames go as raw RGB into its standard input
// and it encodes them (libx264, yuv420p, odd sizes padded by a pixel to even). The preset is
// ultrafast at CRF 21: on the showcase's 360 frames of 1280x720 it spends 8 ms of CPU a
// frame where veryfast at CRF 20 spent 33 (and the default, medium, 177 on the previous
// showcase), for the same quality (luma PSNR 32.4 dB against 32.3) in a file 31% larger
// (75 MB against 57): a clip that renders in real time leaves no core for a slower encoder.
//
// The frames travel over a socket pair rather than a pipe, so that an encoder that stops
// early is an error from send() (MSG_NOSIGNAL) instead of a SIGPIPE that kills the program.
// ffmpeg runs in a process group of its own and dies with the thread that started it (so
// start it from one that outlives the encoder), and its messages are kept to give the
// reason when it fails ("No space left on device").
#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "effects/render/image.hpp"

namespace plume {

class VideoEncoder {
 public:
  // Starts ffmpeg writing the MP4 to `output` (any name: the container is given, not
  // guessed from it). Throws RenderError when ffmpeg is not on PATH or cannot start.
  VideoEncoder(const std::filesystem::path& output, int width, int height, double fps);
  // Without finish(), kills the encoder and waits for it: the video is abandoned.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame of the encoder's size; throws RenderError when ffmpeg has stopped,
  // with its last message.
  void write(const Image& frame);
  // Ends the input and waits for ffmpeg; throws RenderError with ffmpeg's last message
  // unless it succeeded.
  void finish();

 private:
  [[nodiscard]] std::string last_message() const;
  // " (exit status 1): <ffmpeg's last message>"
  [[nodiscard]] std::string failure(int status) const;

  int width_;
  int height_;
  int socket_ = -1;
  pid_t pid_ = -1;
  std::FILE* messages_ = nullptr;
};

}  // namespace plume
