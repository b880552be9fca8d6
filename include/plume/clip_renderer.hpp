#pragma once
// Frames of a World, off-screen: its particles drawn as point sprites by OpenGL on OSMesa (no
// display or GPU needed), its planes as ground and its spring meshes as lit surfaces, read
// back as 8-bit RGB and written as PNG files. Link Plume::render: find_package(Plume COMPONENTS render).
//
//   plume::ClipRenderer renderer(1280, 720);
//   for (int frame = 0; frame < 360; ++frame) {
//     world.advance(1.0 / 30.0);
//     renderer.draw(world);                                   // from the scene's camera
//     renderer.write_png("clip/frame_" + std::to_string(frame) + ".png");
//   }
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include <plume/camera.hpp>
#include <plume/render_error.hpp>
#include <plume/world.hpp>

namespace plume {

class ClipRenderer {
 public:
  // Throws RenderError when the size is not a drawable one or the off-screen context or
  // its shaders cannot be made.
  ClipRenderer(int width, int height);
  ClipRenderer(ClipRenderer&& other) noexcept;
  ClipRenderer& operator=(ClipRenderer&& other) noexcept;
  ClipRenderer(const ClipRenderer&) = delete;
  ClipRenderer& operator=(const ClipRenderer&) = delete;
  ~ClipRenderer();

  // Draws the World as its last step left it, from the scene's camera or from `camera`, on
  // the World's threads. Returns the frame: width x height x 3 bytes of RGB, rows top to
  // bottom, valid until the next draw. The same World state gives the same bytes at any
  // thread count.
  std::span<const std::uint8_t> draw(const World& world);
  std::span<const std::uint8_t> draw(const World& world, const Camera& camera);

  // Writes the last frame drawn as a PNG file, whole or not at all: it appears under its
  // name only once complete. Throws RenderError naming the file and the reason.
  void write_png(std::string_view path) const;

  [[nodiscard]] int width() const noexcept;
  [[nodiscard]] int height() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace plume
