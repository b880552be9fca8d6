#include "effects/cli/render_progress.hpp"

namespace plume::cli {
namespace {

constexpr int kBarWidth = 30;
// A terminal is redrawn at most this often, seconds: enough to look live, no flood.
constexpr double kRedrawInterval = 0.1;

}  // namespace

RenderProgress::RenderProgress(std::FILE* out, std::uint64_t total, bool terminal)
    : out_(out), total_(total), terminal_(terminal) {}

void RenderProgress::update(std::uint64_t done, double seconds) {
  const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
  const double left = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
  if (terminal_) {
    if (done != total_ && seconds - last_drawn_ < kRedrawInterval) return;
    last_drawn_ = seconds;
    const auto filled = static_cast<int>(kBarWidth * done / total_);
    char bar[kBarWidth + 1];
    for (int i = 0; i < kBarWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kBarWidth] = '\0';
    std::fprintf(out_, "\r[%s] %llu/%llu frames  %.1f frames/s  %.0f s left ", bar,
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), rate, left);
    std::fflush(out_);
    line_open_ = true;
    return;
  }
  // One line for every tenth passed: done * 10 >= tenth * total.
  if (done * 10 < next_tenth_ * total_) return;
  while (next_tenth_ <= 10 && done * 10 >= next_tenth_ * total_) ++next_tenth_;
  std::fprintf(out_, "render: %llu/%llu frames (%llu%%), %.1f frames/s, %.0f s left\n",
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
               static_cast<unsigned long long>(100 * done / total_), rate, left);
  std::fflush(out_);
}

void RenderProgress::finish() {
  if (terminal_) std::fputc('\n', out_);
  line_open_ = false;
}

RenderProgress::~RenderProgress() {
  if (!line_open_) return;
  std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace plume::cli
