// The public ClipRenderer (include/plume/clip_renderer.hpp): the Renderer drawing a World's
// public views, and PNG frames written under a temporary name and renamed into place.
#include <plume/clip_renderer.hpp>

#include <tbb/task_arena.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include "effects/render/png_file.hpp"
#include "effects/render/render_scene.hpp"
#include "effects/render/renderer.hpp"

namespace plume {

struct ClipRenderer::Impl {
  Impl(int width, int height) : renderer(width, height) {}
  Renderer renderer;
  const Image* frame = nullptr;
};

ClipRenderer::ClipRenderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {}
ClipRenderer::ClipRenderer(ClipRenderer&& other) noexcept = default;
ClipRenderer& ClipRenderer::operator=(ClipRenderer&& other) noexcept = default;
ClipRenderer::~ClipRenderer() = default;

std::span<const std::uint8_t> ClipRenderer::draw(const World& world) { return draw(world, world.camera()); }

std::span<const std::uint8_t> ClipRenderer::draw(const World& world, const Camera& camera) {
  // The depth sort runs in parallel: on the World's threads, not on whatever arena is current.
  const RenderScene scene{camera, world.particles(), world.planes(), world.light()};
  world.arena().execute([&] { impl_->frame = &impl_->renderer.render(scene); });
  return impl_->frame->rgb;
}

void ClipRenderer::write_png(std::string_view path) const {
  const std::filesystem::path target{std::string(path)};
  if (impl_->frame == nullptr) throw RenderError("cannot write PNG \"" + target.string() + "\": no frame drawn yet");
  // Beside the target, so the rename stays on one file system and is atomic.
  std::filesystem::path staged = target;
  staged += ".partial";
  std::FILE* file = std::fopen(staged.c_str(), "wb");
  if (file == nullptr) {
    throw RenderError("cannot write PNG \"" + target.string() + "\": " + std::strerror(errno));
  }
  try {
    plume::write_png(file, *impl_->frame, target);  // the free function, not this member
  } catch (...) {
    std::fclose(file);
    std::filesystem::remove(staged);
    throw;
  }
  const bool flushed = std::fflush(file) == 0;
  const int flush_error = errno;
  if (std::fclose(file) != 0 || !flushed) {
    const int error = flushed ? errno : flush_error;
    std::filesystem::remove(staged);
    throw RenderError("cannot write PNG \"" + target.string() + "\": " + std::strerror(error));
  }
  std::error_code renamed;
  std::filesystem::rename(staged, target, renamed);
  if (renamed) {
    std::filesystem::remove(staged);
    throw RenderError("cannot write PNG \"" + target.string() + "\": " + renamed.message());
  }
}

int ClipRenderer::width() const noexcept { return impl_->renderer.width(); }
int ClipRenderer::height() const noexcept { return impl_->renderer.height(); }

}  // namespace plume
