// W6 render: 1,000,000 point sprites at 1280x720 through OSMesa, time per frame.
//
// The points are W1's rain block (a 100 m square up to ten metres high) seen from above
// one edge, each 0.15 m across, half transparent, coloured by position.
//   W6/render/N         the renderer's whole frame for an additive pool (fireworks' sparks,
//                       the effect that reaches a million): upload, draw, wait, read back.
//   W6/render_sorted/N  the same for an alpha-blended pool (smoke, snow): the parallel
//                       back-to-front depth sort and the gather into that order come first,
//                       and llvmpipe bins depth-ordered points more slowly than points in
//                       pool order, which lie together on screen.
//   W6/bare/N           the bound: the same columns uploaded and drawn with the same shaders
//                       in one call on a context of its own, then waited for; no sort, no
//                       readback.
// Each reports page_faults a frame: pages the process maps in afresh while drawing (the
// render context keeps freed heap so that llvmpipe's per-frame bins reuse their pages).
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <array>
#include <cmath>
#include <string>

#include "bench/bench_arena.hpp"
#include "effects/render/gl_context.hpp"
#include "effects/render/gl_program.hpp"
#include "effects/render/renderer.hpp"
#include "effects/render/shaders.hpp"
#include "effects/render/view_transform.hpp"
#include "effects/world/pool_view.hpp"
#include "emitters/rain_block.hpp"

namespace plume::bench {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr std::size_t kParticles = 1'000'000;

Camera w6_camera() {
  Camera camera;
  camera.eye = {0.0f, 30.0f, 80.0f};
  camera.target = {0.0f, 0.0f, -10.0f};
  camera.up = {0.0f, 1.0f, 0.0f};
  camera.fov_degrees = 50.0f;
  return camera;
}

ParticlePool w6_pool() {
  ParticlePool pool(PoolDescription{kParticles, ColumnGroup::colour | ColumnGroup::size});
  spawn_rain_block(pool, kParticles);
  for (std::size_t i = 0; i < kParticles; ++i) {
    const float x = pool.column(Attribute::px)[i], z = pool.column(Attribute::pz)[i];
    pool.column(Attribute::red)[i] = 0.5f + 0.5f * std::sin(0.1f * x);
    pool.column(Attribute::green)[i] = 0.6f;
    pool.column(Attribute::blue)[i] = 0.5f + 0.5f * std::cos(0.1f * z);
    pool.column(Attribute::alpha)[i] = 0.5f;
    pool.column(Attribute::size)[i] = 0.15f;
  }
  return pool;
}

long minor_page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

void count_page_faults(benchmark::State& state, long before) {
  state.counters["page_faults"] =
      benchmark::Counter(static_cast<double>(minor_page_faults() - before), benchmark::Counter::kAvgIterations);
}

void w6_render(benchmark::State& state, BlendMode blend) {
  const ParticlePool pool = w6_pool();
  Renderer renderer(kWidth, kHeight);
  const std::array<ParticleView, 1> layers = {pool_view(pool, blend)};
  const RenderScene scene{w6_camera(), layers, {}};
  const long faults = minor_page_faults();
  for (auto _ : state) arena().execute([&] { benchmark::DoNotOptimize(renderer.render(scene).rgb.data()); });
  count_page_faults(state, faults);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kParticles));
}

void w6_bare(benchmark::State& state) {
  const ParticlePool pool = w6_pool();
  const GlContext context(kWidth, kHeight);
  const GlProgram program("sprite",
                          std::string(shaders::kParticleAttributes) + std::string(shaders::kSpriteVertexBody),
                          shaders::kSpriteFragment);
  const ViewTransform view = view_transform(w6_camera(), kWidth, kHeight);
  program.use();
  glUniformMatrix4fv(program.uniform("view_projection"), 1, GL_FALSE, view.view_projection.data());
  glUniform3f(program.uniform("eye"), view.eye.x(), view.eye.y(), view.eye.z());
  glUniform1f(program.uniform("pixels_per_metre"), view.pixels_per_metre);
  glUniform1f(program.uniform("min_pixels"), RenderStyle{}.min_pixels);
  glUniform1f(program.uniform("max_pixels"), 255.0f);
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  constexpr std::array<Attribute, 8> kColumns = {Attribute::px,  Attribute::py,    Attribute::pz,
                                                 Attribute::red, Attribute::green, Attribute::blue,
                                                 Attribute::alpha, Attribute::size};
  std::array<GLuint, 8> buffers{};
  glGenBuffers(8, buffers.data());
  for (GLuint a = 0; a < 8; ++a) {
    glBindBuffer(GL_ARRAY_BUFFER, buffers[a]);
    glBufferData(GL_ARRAY_BUFFER, kParticles * sizeof(float), nullptr, GL_STREAM_DRAW);
    glVertexAttribPointer(a, 1, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(a);
  }
  glEnable(GL_PROGRAM_POINT_SIZE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  const long faults = minor_page_faults();
  for (auto _ : state) {
    for (GLuint a = 0; a < 8; ++a) {
      glBindBuffer(GL_ARRAY_BUFFER, buffers[a]);
      glBufferSubData(GL_ARRAY_BUFFER, 0, kParticles * sizeof(float), pool.column(kColumns[a]));
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(kParticles));
    context.finish();
  }
  count_page_faults(state, faults);
  glDeleteBuffers(8, buffers.data());
  glDeleteVertexArrays(1, &vao);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kParticles));
}

const int registered =
    (benchmark::RegisterBenchmark("W6/render/1000000", w6_render, BlendMode::additive)
         ->Unit(benchmark::kMillisecond)
         ->UseRealTime(),
     benchmark::RegisterBenchmark("W6/render_sorted/1000000", w6_render, BlendMode::alpha)
         ->Unit(benchmark::kMillisecond)
         ->UseRealTime(),
     benchmark::RegisterBenchmark("W6/bare/1000000", w6_bare)->Unit(benchmark::kMillisecond)->UseRealTime(), 0);

}  // namespace
}  // namespace plume::bench
