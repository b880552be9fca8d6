#include "effects/render/trail_ribbons.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/parallel.hpp"
#include "effects/render/trail_shaders.hpp"
#include "effects/scene/trail_values.hpp"

namespace plume {
namespace {

// A vertex: x, y, z, premultiplied r, g, b, a, and its side of the ribbon (-1 or +1).
constexpr std::size_t kFloats = 8;

// Particles per task: each writes 2 L + 2 vertices, some 150 floats for L = 8.
constexpr std::size_t kRibbonGrain = 1024;

std::size_t stride_of(const ParticleView& layer) { return 2 * std::size_t{trail_points(layer.trail)} + 2; }

float value_or(std::span<const float> column, std::size_t i, float fallback) {
  return column.empty() ? fallback : column[i];
}

}  // namespace

TrailRibbons::TrailRibbons() : program_("trail", shaders::kTrailVertex, shaders::kTrailFragment) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  const auto offset = [](std::size_t floats) { return reinterpret_cast<const void*>(floats * sizeof(float)); };
  constexpr GLsizei kStride = kFloats * sizeof(float);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, offset(0));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, kStride, offset(3));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, kStride, offset(7));
  for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
}

TrailRibbons::~TrailRibbons() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
}

std::size_t TrailRibbons::build(const ParticleView& layer, const TrailHistory::Layer& h, const ViewTransform& view,
                                const std::array<float, 4>& fallback, float min_pixels, std::size_t first) {
  const std::size_t n = layer.count;
  const std::size_t stride = stride_of(layer);
  const std::size_t points = trail_points(layer.trail);
  const float width = layer.trail.width, fade = layer.trail.fade;
  const Vec3f eye = view.eye, forward = view.forward;
  const float pixels_per_metre = view.pixels_per_metre;
  float* out = vertices_.data() + first * kFloats;
  parallel_blocks(n, kRibbonGrain, [&](std::size_t begin, std::size_t end) {
    std::array<Vec3f, kMaxTrailLength> p;
    for (std::size_t k = begin; k != end; ++k) {
      const std::size_t i = h.order[k];
      const std::size_t row = h.row_of[k];
      // The live position, then the samples, newest first.
      p[0] = Vec3f(layer.x[i], layer.y[i], layer.z[i]);
      const std::size_t count = row < h.rows ? h.counts[row] : 0;
      for (std::size_t s = 1; s <= count; ++s) {
        const std::size_t slot = (h.frames - s) % h.ring + row * h.ring;
        p[s] = Vec3f(h.x[slot], h.y[slot], h.z[slot]);
      }
      const std::size_t m = count + 1;
      const float r = value_or(layer.red, i, fallback[0]), g = value_or(layer.green, i, fallback[1]);
      const float b = value_or(layer.blue, i, fallback[2]);
      const float a = std::clamp(value_or(layer.alpha, i, fallback[3]), 0.0f, 1.0f);
      float* v = out + k * stride * kFloats;
      const auto put = [&](const Vec3f& q, float alpha, float edge) {
        v[0] = q.x(), v[1] = q.y(), v[2] = q.z();
        v[3] = r * alpha, v[4] = g * alpha, v[5] = b * alpha, v[6] = alpha, v[7] = edge;
        v += kFloats;
      };
      for (std::size_t j = 0; j < m; ++j) {
        const Vec3f tangent = p[j == 0 ? 0 : j - 1] - p[std::min(j + 1, m - 1)];
        Vec3f side = tangent.cross(eye - p[j]);
        const float length = side.norm();
        side = length > 0.0f ? Vec3f(side / length) : Vec3f::Zero();
        const float t = static_cast<float>(j) / static_cast<float>(points - 1);
        float half = 0.5f * width * (1.0f - t);
        float alpha = a * std::pow(1.0f - t, fade);
        const float min_half = 0.5f * min_pixels * std::max((p[j] - eye).dot(forward), 0.0f) / pixels_per_metre;
        if (half < min_half) {
          alpha *= half / min_half;
          half = min_half;
        }
        if (j == 0) put(p[0] + half * side, alpha, -1.0f);  // joins the strip before: a repeat
        put(p[j] + half * side, alpha, -1.0f);
        put(p[j] - half * side, alpha, 1.0f);
      }
      // Repeats of the last vertex fill the stride and join the strip after.
      const float* last = v - kFloats;
      for (std::size_t e = 2 * m + 1; e < stride; ++e, v += kFloats) std::copy_n(last, kFloats, v);
    }
  });
  return n * stride;
}

void TrailRibbons::draw(std::span<const ParticleView> layers, const TrailHistory& history, const ViewTransform& view,
                        const std::array<float, 4>& fallback_colour, float min_pixels) {
  std::size_t total = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (history.layer_of(l) != nullptr) total += layers[l].count * stride_of(layers[l]);
  }
  if (total == 0) return;
  if (vertices_.size() < total * kFloats) vertices_.resize(total * kFloats);
  std::size_t first = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (const TrailHistory::Layer* h = history.layer_of(l)) {
      first += build(layers[l], *h, view, fallback_colour, min_pixels, first);
    }
  }
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  if (total > capacity_) {
    capacity_ = std::max(total, 2 * capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity_ * kFloats * sizeof(float)), nullptr,
                 GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(total * kFloats * sizeof(float)), vertices_.data());
  program_.use();
  glUniformMatrix4fv(program_.uniform("view_projection"), 1, GL_FALSE, view.view_projection.data());
  glDepthMask(GL_FALSE);
  first = 0;
  for (std::size_t l = 0; l < layers.size(); ++l) {
    if (history.layer_of(l) == nullptr) continue;
    const std::size_t n = layers[l].count * stride_of(layers[l]);
    if (layers[l].blend == BlendMode::additive) {
      glBlendFunc(GL_ONE, GL_ONE);
    } else {
      glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    glDrawArrays(GL_TRIANGLE_STRIP, static_cast<GLint>(first), static_cast<GLsizei>(n));
    first += n;
  }
}

}  // namespace plume
