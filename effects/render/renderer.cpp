#include "effects/render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "core/parallel.hpp"
#include "core/plane_collider.hpp"
#include "effects/render/depth_sort.hpp"
#include "effects/render/shaders.hpp"
#include "effects/render/spring_surface.hpp"
#include "effects/render/view_transform.hpp"
#include "effects/scene/float3_conversion.hpp"

namespace plume {
namespace {

// Particles per task in the parallel key and gather loops: big enough that a task
// outweighs its scheduling, small enough to balance two to sixteen cores on 100,000 keys.
constexpr std::size_t kGrain = 16384;

// Springs' line vertices carry the first seven: position and colour.
constexpr GLuint kLineFloats = 7;

// The attributes in shader order (shaders::kParticleAttributes): position, colour, size,
// and the velocity the streak is made from (times the layer's stretch); null where the
// layer has no such column or is not stretched, so the default stands in.
std::array<const float*, 11> columns_of(const ParticleView& layer) {
  const auto column = [](std::span<const float> c) { return c.empty() ? nullptr : c.data(); };
  const auto streak = [&](std::span<const float> v) { return layer.stretch > 0.0f ? column(v) : nullptr; };
  return {column(layer.x),     column(layer.y),    column(layer.z),     column(layer.red),
          column(layer.green), column(layer.blue), column(layer.alpha), column(layer.size),
          streak(layer.vx),    streak(layer.vy),   streak(layer.vz)};
}


std::string with_attributes(std::string_view body) {
  std::string source(shaders::kParticleAttributes);
  source += body;
  return source;
}

// Ascending order of the result is descending order of depth: back to front. Flipping the
// sign bit orders non-negative floats as integers; flipping all bits orders the negative.
std::uint32_t back_to_front(float depth) {
  const auto bits = std::bit_cast<std::uint32_t>(-depth);
  return (bits & 0x80000000u) != 0 ? ~bits : bits | 0x80000000u;
}

float default_value(const RenderStyle& style, std::size_t column) {
  if (column < 3 || column > 7) return 0.0f;
  return column < 7 ? style.default_colour[column - 3] : style.default_size;
}

// A patch of a plane around the foot of the camera's target on it, big enough to reach the
// horizon of a typical scene.
struct GroundPatch {
  std::array<float, 20> vertices;  // four corners: x, y, z, u, v
  float extent;
};

GroundPatch ground_patch(const PlaneView& ground, const ViewTransform& view, const Vec3f& target) {
  const Plane plane{to_vec3f(ground.point), to_vec3f(ground.normal)};
  const Vec3f n = plane.normal;
  const Vec3f foot = view.eye - n * (view.eye - plane.point).dot(n);
  const Vec3f centre = target - n * (target - plane.point).dot(n);
  const float height = (view.eye - plane.point).dot(n);
  const float extent = std::max(40.0f, 4.0f * std::abs(height) + 2.0f * (centre - foot).norm());
  const Vec3f helper = std::abs(n.x()) < 0.9f ? Vec3f::UnitX() : Vec3f::UnitY();
  const Vec3f u = n.cross(helper).normalized();
  const Vec3f v = n.cross(u);
  GroundPatch patch{{}, extent};
  const float corners[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (int c = 0; c < 4; ++c) {
    const float a = corners[c][0] * extent, b = corners[c][1] * extent;
    const Vec3f p = centre + a * u + b * v;
    float* out = patch.vertices.data() + c * 5;
    out[0] = p.x();
    out[1] = p.y();
    out[2] = p.z();
    // Grid coordinates in metres from the whole metre of the plane nearest the patch's
    // centre: the grid stays on the plane's own metres and the fade centres on the patch.
    out[3] = (p - plane.point).dot(u) - std::round((centre - plane.point).dot(u));
    out[4] = (p - plane.point).dot(v) - std::round((centre - plane.point).dot(v));
  }
  return patch;
}

void set_view(const GlProgram& program, const ViewTransform& view) {
  glUniformMatrix4fv(program.uniform("view_projection"), 1, GL_FALSE, view.view_projection.data());
}

}  // namespace

// An alpha layer the sorted sprites are gathered from: where its numbering starts, and its
// columns (null where the pool lacks one: the default).
struct Renderer::Source {
  std::size_t start;
  std::array<const float*, kAttributes> columns;
  float stretch;
};

Renderer::Renderer(int width, int height, RenderStyle style)
    : context_(width, height),
      style_(style),
      sprites_("sprite", with_attributes(shaders::kSpriteVertexBody), shaders::kSpriteFragment),
      lines_("spring", with_attributes(shaders::kLineVertexBody), shaders::kLineFragment),
      ground_("ground", shaders::kGroundVertex, shaders::kGroundFragment),
      surfaces_("surface", with_attributes(shaders::kSurfaceVertexBody), shaders::kSurfaceFragment),
      image_(width, height) {
  if (style_.quality == RenderQuality::final) hdr_.emplace(width, height);
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_POINT_SIZE_RANGE, range);
  max_point_pixels_ = range[1];

  glGenVertexArrays(1, &particle_vao_);
  glBindVertexArray(particle_vao_);
  glGenBuffers(kAttributes, columns_.data());
  for (GLuint a = 0; a < kAttributes; ++a) {
    glBindBuffer(GL_ARRAY_BUFFER, columns_[a]);
    glVertexAttribPointer(a, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(a);
  }

  // Line vertices interleave the first seven particle attributes; a spring has no size.
  glGenVertexArrays(1, &line_vao_);
  glBindVertexArray(line_vao_);
  glGenBuffers(1, &line_vertices_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices_);
  for (GLuint a = 0; a < kLineFloats; ++a) {
    glVertexAttribPointer(a, 1, GL_FLOAT, GL_FALSE, kLineFloats * sizeof(float),
                          reinterpret_cast<const void*>(a * sizeof(float)));
    glEnableVertexAttribArray(a);
  }

  glGenVertexArrays(1, &ground_vao_);
  glBindVertexArray(ground_vao_);
  glGenBuffers(1, &ground_vertices_);
  glBindBuffer(GL_ARRAY_BUFFER, ground_vertices_);
  glBufferData(GL_ARRAY_BUFFER, sizeof(GroundPatch::vertices), nullptr, GL_STREAM_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);

  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_BLEND);
  glDepthFunc(GL_LESS);
  glViewport(0, 0, width, height);
}

Renderer::~Renderer() {
  glDeleteBuffers(kAttributes, columns_.data());
  glDeleteBuffers(1, &line_vertices_);
  glDeleteBuffers(1, &ground_vertices_);
  glDeleteVertexArrays(1, &particle_vao_);
  glDeleteVertexArrays(1, &line_vao_);
  glDeleteVertexArrays(1, &ground_vao_);
}

const Image& Renderer::render(const RenderScene& scene) { return *render_sample(scene, 0, 1); }

void Renderer::observe(const RenderScene& scene) {
  trail_history_.match(scene.layers);
  trail_history_.commit(scene.layers);
}

const Image* Renderer::render_sample(const RenderScene& scene, int sample, int samples) {
  const ViewTransform view = view_transform(scene.camera, width(), height());
  find_surfaces(scene);
  const RenderScene sprites{scene.camera, sprite_layers_, scene.grounds};
  sort_alpha(sprites, view);
  if (style_.quality == RenderQuality::final) {
    looks_.shade(sprites.layers, scene.light, {keys_.data(), sorted_},
                 {staging_[3].data(), staging_[4].data(), staging_[5].data()}, style_.default_size);
  }
  upload(sprites);
  looks_.upload(sprites.layers, {keys_.data(), sorted_}, additive_);

  if (hdr_) {
    hdr_->bind();
  } else if (motion_blur_) {  // the last sample left the accumulator bound
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width(), height());
  }
  glClearColor(style_.background[0], style_.background[1], style_.background[2], 1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // Depth is tested only where something wrote it: testing costs llvmpipe a read per
  // fragment, and sprites alone never hide one another.
  glEnable(GL_DEPTH_TEST);
  draw_grounds(scene, view);
  const bool surfaces_drawn = draw_surfaces(scene, view);
  const bool depth_written = draw_springs(scene, view) || surfaces_drawn || !scene.grounds.empty();
  draw_trails(scene, view, depth_written);
  draw_sprites(scene, view, depth_written);
  if (samples > 1) {
    if (!motion_blur_) motion_blur_ = std::make_unique<MotionBlur>(width(), height());
    const float weight = 1.0f / static_cast<float>(samples);
    if (hdr_) {
      motion_blur_->add(hdr_->colour_texture(), weight, sample == 0);
    } else {
      motion_blur_->add_framebuffer(weight, sample == 0);
    }
    if (sample + 1 < samples) return nullptr;
    motion_blur_->write(hdr_ ? hdr_->framebuffer() : 0);
  }
  if (hdr_) hdr_->resolve(style_.exposure, style_.bloom);
  read_back();
  trail_history_.commit(scene.layers);
  return &image_;
}

void Renderer::draw_trails(const RenderScene& scene, const ViewTransform& view, bool depth_written) {
  trail_history_.match(scene.layers);
  if (!trail_history_.any(scene.layers)) return;
  if (!trail_ribbons_) trail_ribbons_ = std::make_unique<TrailRibbons>();
  glDepthMask(GL_FALSE);
  if (depth_written) {
    glEnable(GL_DEPTH_TEST);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  trail_ribbons_->draw(scene.layers, trail_history_, view, style_.default_colour, style_.min_pixels);
}

void Renderer::find_surfaces(const RenderScene& scene) {
  layer_surfaces_.assign(scene.layers.size(), nullptr);
  sprite_layers_.clear();
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    const ParticleView& layer = scene.layers[l];
    if (!layer.springs.empty()) {
      const auto same = [&](const Surface& s) {
        return s.springs == layer.springs.data() && s.spring_ends == layer.springs.size() && s.particles == layer.count;
      };
      auto found = std::find_if(surfaces_found_.begin(), surfaces_found_.end(), same);
      if (found == surfaces_found_.end()) {
        surfaces_found_.push_back({layer.springs.data(), layer.springs.size(), layer.count,
                                   surface_triangles(layer.springs, layer.x, layer.y, layer.z)});
        found = surfaces_found_.end() - 1;
      }
      if (!found->triangles.empty()) {
        layer_surfaces_[l] = &*found;
        continue;
      }
    }
    sprite_layers_.push_back(layer);
  }
}

void Renderer::sort_alpha(const RenderScene& scene, const ViewTransform& view) {
  sorted_ = 0;
  additive_ = 0;
  sorted_stretched_ = false;
  additive_stretched_ = false;
  for (const ParticleView& layer : scene.layers) {
    const bool alpha = layer.blend == BlendMode::alpha;
    (alpha ? sorted_ : additive_) += layer.count;
    if (layer.stretch > 0.0f) (alpha ? sorted_stretched_ : additive_stretched_) = true;
  }
  if (sorted_ == 0) return;
  if (keys_.size() < sorted_) {
    keys_.resize(sorted_);
    for (std::vector<float>& column : staging_) column.resize(sorted_);
  }

  // Keys: depth along the line of sight, back to front, over the alpha layers' particles
  // numbered one after another.
  std::size_t first = 0;
  for (const ParticleView& layer : scene.layers) {
    if (layer.blend != BlendMode::alpha) continue;
    const float* x = layer.x.data();
    const float* y = layer.y.data();
    const float* z = layer.z.data();
    std::uint64_t* keys = keys_.data() + first;
    const std::uint64_t base = first;
    const Vec3f eye = view.eye, forward = view.forward;
    parallel_blocks(layer.count, kGrain, [=](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i != end; ++i) {
        const float depth =
            (x[i] - eye.x()) * forward.x() + (y[i] - eye.y()) * forward.y() + (z[i] - eye.z()) * forward.z();
        keys[i] = (std::uint64_t{back_to_front(depth)} << 32) | (base + i);
      }
    });
    first += layer.count;
  }
  depth_sort_.sort(std::span<std::uint64_t>(keys_.data(), sorted_));

  // Gather every attribute in sorted order.
  std::vector<Source>& sources = sources_;
  sources.clear();
  first = 0;
  for (const ParticleView& layer : scene.layers) {
    if (layer.blend != BlendMode::alpha) continue;
    sources.push_back(Source{first, columns_of(layer), layer.stretch});
    first += layer.count;
  }
  std::array<float, kAttributes> defaults{};
  for (std::size_t c = 0; c < kAttributes; ++c) defaults[c] = default_value(style_, c);
  std::array<float*, kAttributes> out{};
  for (std::size_t c = 0; c < kAttributes; ++c) out[c] = staging_[c].data();
  const std::uint64_t* keys = keys_.data();
  const Source* source_list = sources.data();
  const std::size_t source_count = sources.size();
  const std::size_t gathered = sorted_stretched_ ? kAttributes : kRoundAttributes;
  parallel_blocks(sorted_, kGrain, [=](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k != end; ++k) {
      const auto j = static_cast<std::size_t>(keys[k] & 0xffffffffu);
      std::size_t s = source_count - 1;
      while (source_list[s].start > j) --s;
      const std::size_t i = j - source_list[s].start;
      for (std::size_t c = 0; c < gathered; ++c) {
        const float* column = source_list[s].columns[c];
        const float scale = c < kRoundAttributes ? 1.0f : source_list[s].stretch;
        out[c][k] = column != nullptr ? scale * column[i] : defaults[c];
      }
    }
  });
}

void Renderer::upload(const RenderScene& scene) {
  const std::size_t total = sorted_ + additive_;
  if (total > capacity_) {
    capacity_ = std::max(total, 2 * capacity_);
    for (GLuint buffer : columns_) {
      glBindBuffer(GL_ARRAY_BUFFER, buffer);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * sizeof(float)), nullptr, GL_STREAM_DRAW);
    }
  }
  for (std::size_t c = 0; c < kAttributes; ++c) {
    const bool streak = c >= kRoundAttributes;
    glBindBuffer(GL_ARRAY_BUFFER, columns_[c]);
    if (sorted_ > 0 && (!streak || sorted_stretched_)) {
      glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(sorted_ * sizeof(float)), staging_[c].data());
    }
    if (streak && !additive_stretched_) continue;
    std::size_t offset = sorted_;
    for (const ParticleView& layer : scene.layers) {
      const std::size_t n = layer.count;
      if (layer.blend != BlendMode::additive || n == 0) continue;
      const float* data = columns_of(layer)[c];
      if (data == nullptr || streak) {
        if (fill_.size() < n) fill_.resize(n);
        if (data == nullptr) {
          std::fill_n(fill_.begin(), n, default_value(style_, c));
        } else {
          const float stretch = layer.stretch;
          std::transform(data, data + n, fill_.begin(), [stretch](float v) { return stretch * v; });
        }
        data = fill_.data();
      }
      glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset * sizeof(float)),
                      static_cast<GLsizeiptr>(n * sizeof(float)), data);
      offset += n;
    }
  }
}

void Renderer::draw_grounds(const RenderScene& scene, const ViewTransform& view) {
  if (scene.grounds.empty()) return;
  ground_.use();
  set_view(ground_, view);
  glUniform3f(ground_.uniform("tint"), style_.ground_tint[0], style_.ground_tint[1], style_.ground_tint[2]);
  glBindVertexArray(ground_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, ground_vertices_);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_TRUE);
  for (const PlaneView& plane : scene.grounds) {
    // Planes are one-sided: seen from behind, the eye is inside the solid.
    if ((view.eye - to_vec3f(plane.point)).dot(to_vec3f(plane.normal)) <= 0.0f) continue;
    const GroundPatch patch = ground_patch(plane, view, to_vec3f(scene.camera.target));
    glUniform1f(ground_.uniform("extent"), patch.extent);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof patch.vertices, patch.vertices.data());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
}

bool Renderer::draw_surfaces(const RenderScene& scene, const ViewTransform& view) {
  // Three corners a triangle, laid out as spring ends: position and colour.
  line_data_.clear();
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    if (layer_surfaces_[l] == nullptr) continue;
    const std::array<const float*, kAttributes> columns = columns_of(scene.layers[l]);
    for (const std::uint32_t corner : layer_surfaces_[l]->triangles) {
      for (std::size_t c = 0; c < kLineFloats; ++c) {
        line_data_.push_back(columns[c] != nullptr ? columns[c][corner] : default_value(style_, c));
      }
    }
  }
  // The colliders' in the same layout: position, tint and an opaque alpha.
  const std::array<float, 3>& tint = style_.collider_tint;
  for (const ColliderView& collider : scene.colliders) {
    for (const std::uint32_t corner : collider.triangles) {
      const float* p = collider.positions.data() + 3 * static_cast<std::size_t>(corner);
      line_data_.insert(line_data_.end(), {p[0], p[1], p[2], tint[0], tint[1], tint[2], 1.0f});
    }
  }
  if (line_data_.empty()) return false;
  const std::array<float, 3>& towards = style_.light_direction;
  const Vec3f light = Vec3f(towards[0], towards[1], towards[2]).normalized();
  surfaces_.use();
  set_view(surfaces_, view);
  glUniform3f(surfaces_.uniform("eye"), view.eye.x(), view.eye.y(), view.eye.z());
  glUniform3f(surfaces_.uniform("light_direction"), light.x(), light.y(), light.z());
  glUniform1f(surfaces_.uniform("ambient"), style_.ambient);
  glUniform1f(surfaces_.uniform("translucency"), style_.translucency);
  glUniform1f(surfaces_.uniform("specular"), style_.specular);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_data_.size() * sizeof(float)), line_data_.data(),
               GL_STREAM_DRAW);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDepthMask(GL_TRUE);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(line_data_.size() / kLineFloats));
  return true;
}

bool Renderer::draw_springs(const RenderScene& scene, const ViewTransform& view) {
  line_data_.clear();
  for (std::size_t l = 0; l < scene.layers.size(); ++l) {
    // A surface stands for its springs unless they are asked for as well.
    if (layer_surfaces_[l] != nullptr && !style_.spring_lines) continue;
    const ParticleView& layer = scene.layers[l];
    const std::size_t n = layer.count;
    const std::array<const float*, kAttributes> columns = columns_of(layer);
    for (std::size_t k = 0; k + 1 < layer.springs.size(); k += 2) {
      const std::uint32_t a = layer.springs[k], b = layer.springs[k + 1];
      if (a >= n || b >= n) continue;
      for (const std::uint32_t end : {a, b}) {
        for (std::size_t c = 0; c < kLineFloats; ++c) {
          line_data_.push_back(columns[c] != nullptr ? columns[c][end] : default_value(style_, c));
        }
      }
    }
  }
  if (line_data_.empty()) return false;
  lines_.use();
  set_view(lines_, view);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vertices_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_data_.size() * sizeof(float)), line_data_.data(),
               GL_STREAM_DRAW);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_TRUE);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(line_data_.size() / kLineFloats));
  return true;
}

void Renderer::draw_sprites(const RenderScene& scene, const ViewTransform& view, bool depth_written) {
  if (sorted_ + additive_ == 0) return;
  sprites_.use();
  // Soft particles: the ground planes' equations, and the camera's axes on screen.
  constexpr std::size_t kSoftPlanes = 4;
  const std::size_t soft = style_.soft_particles ? std::min(scene.grounds.size(), kSoftPlanes) : 0;
  std::array<float, 4 * kSoftPlanes> planes{};
  for (std::size_t i = 0; i < soft; ++i) {
    const Plane plane{to_vec3f(scene.grounds[i].point), to_vec3f(scene.grounds[i].normal)};
    const Vec3f n = plane.normal.normalized();
    planes[4 * i] = n.x();
    planes[4 * i + 1] = n.y();
    planes[4 * i + 2] = n.z();
    planes[4 * i + 3] = n.dot(plane.point);
  }
  const Vec3f camera_up = to_vec3f(scene.camera.up);
  const Vec3f right = view.forward.cross(camera_up).normalized();
  const Vec3f up = right.cross(view.forward);
  glUniform1i(sprites_.uniform("soft_planes"), static_cast<GLint>(soft));
  glUniform1f(sprites_.uniform("soft_radius"), style_.soft_radius);
  glUniform4fv(sprites_.uniform("planes"), static_cast<GLsizei>(kSoftPlanes), planes.data());
  glUniform3f(sprites_.uniform("right"), right.x(), right.y(), right.z());
  glUniform3f(sprites_.uniform("up"), up.x(), up.y(), up.z());
  set_view(sprites_, view);
  glUniform3f(sprites_.uniform("eye"), view.eye.x(), view.eye.y(), view.eye.z());
  glUniform1f(sprites_.uniform("pixels_per_metre"), view.pixels_per_metre);
  glUniform1f(sprites_.uniform("min_pixels"), style_.min_pixels);
  glUniform1f(sprites_.uniform("max_pixels"), max_point_pixels_);
  glUniform2f(sprites_.uniform("viewport"), static_cast<float>(width()), static_cast<float>(height()));
  glBindVertexArray(particle_vao_);
  looks_.bind(sprites_);
  glDepthMask(GL_FALSE);
  if (!depth_written) glDisable(GL_DEPTH_TEST);
  // The streak comes from its buffers only where a layer is stretched, else it is zero.
  const auto streaks = [&](bool stretched) {
    glUniform1i(sprites_.uniform("stretched"), stretched ? 1 : 0);
    for (GLuint a = kRoundAttributes; a < kAttributes; ++a) {
      if (stretched) {
        glEnableVertexAttribArray(a);
      } else {
        glDisableVertexAttribArray(a);
        glVertexAttrib1f(a, 0.0f);
      }
    }
  };
  // Alpha sprites back to front, then additive light, which adds up in any order.
  if (sorted_ > 0) {
    streaks(sorted_stretched_);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(sorted_));
  }
  if (additive_ > 0) {
    streaks(additive_stretched_);
    glBlendFunc(GL_ONE, GL_ONE);
    glDrawArrays(GL_POINTS, static_cast<GLint>(sorted_), static_cast<GLsizei>(additive_));
  }
}

void Renderer::read_back() {
  context_.finish();
  // Serial: a few milliseconds at 1280x720, and parallel it would leave oneTBB's workers
  // spinning into the next frame while llvmpipe's own threads want the cores.
  const std::uint8_t* rgba = context_.pixels();
  std::uint8_t* rgb = image_.rgb.data();
  const std::size_t pixels = static_cast<std::size_t>(width()) * static_cast<std::size_t>(height());
  for (std::size_t i = 0; i < pixels; ++i) {
    rgb[3 * i] = rgba[4 * i];
    rgb[3 * i + 1] = rgba[4 * i + 1];
    rgb[3 * i + 2] = rgba[4 * i + 2];
  }
}

}  // namespace plume
