// W7 colliders: W1's rain block (gravity, drag f = -0.1 v, ground plane y = 0 with
// restitution 0.5, dt = 1/240 s, explicit Euler) against 64 spheres, 64 boxes and a height
// field spread over the block's 100 m x 100 m. Time per step, beside W1/euler/N.
//
// The block falls onto the colliders as it is stepped, so a step costs more the later it is.
// Each benchmark here times a fixed stretch of steps, the same for any build: a faster build
// is not given more and later (dearer) steps. W7/colliders, /colliders_events, /sdf and
// /broad_phase time steps 2 to 121 (the first half second of the rain); the settled ones 60
// steps of a block that has settled.
//
// W7/broad_phase/<colliders>: the same block against that many spheres over the same area
// (each a metre across), for what the broad phase costs as colliders grow;
// W7/grid_build/<colliders>: one rebuild of the grid over them, what a moving collider costs.
// W7/colliders_settled/<N>: the same block 3 s later, settled on the terrain, the rocks and
// the roofs, every particle stepped; W7/colliders_resting/<N>: the same with particles at rest
// on the rough colliders skipping their steps between checks every 8 steps
// (systems/particle_rest.hpp), as snow does.
// W7/colliders_events: W7/colliders with every impact recorded, 1024 kept a step (what
// collision events and on_collision cost); the counter says how many impacts a step had.
//
// W7/sdf: the same block against 16 rocks, each a level set of a 4 m sphere at 10 cm voxels
// written by OpenVDB at the benchmark's start and read back as Plume's lattice (one lattice,
// shared), sunk half into the ground on a 4 x 4 lattice over the block.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "bench/bench_arena.hpp"
#include "effects/scene/level_set_file.hpp"
#include "emitters/rain_block.hpp"
#include "systems/particle_system.hpp"
#include "tests/core/colliders/height_field_grid.hpp"
#include "tests/effects/scene/level_set_files.hpp"

namespace plume::bench {
namespace {

constexpr double kStep = 1.0 / 240.0;

ParticleModel w1_model() {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.1f}};
  Plane ground;
  ground.restitution = 0.5f;
  model.planes = {ground};
  return model;
}

// Position k of `count` on a square lattice over x, z in [-50, 50].
Vec3f lattice(int k, int count, float y) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
  const float pitch = 100.0f / static_cast<float>(side);
  return {-50.0f + pitch * (0.5f + static_cast<float>(k % side)), y,
          -50.0f + pitch * (0.5f + static_cast<float>(k / side))};
}

Collider rock(const Vec3f& centre, float radius) {
  Collider c;
  c.shape = SolidSphere{centre, radius};
  c.restitution = 0.3f;
  c.friction = 0.4f;
  return c;
}

// Rolling terrain, 129 x 129 samples over the block, up to 0.5 m high.
Collider terrain() {
  Collider c;
  c.shape = test::square_height_field({-50.0f, 0.0f, -50.0f}, 100.0f, 0.5f, 129, [](std::size_t i, std::size_t j) {
    return 0.25f * (2.0f + std::sin(0.3f * static_cast<float>(i)) + std::cos(0.2f * static_cast<float>(j)));
  });
  c.restitution = 0.2f;
  c.friction = 0.5f;
  return c;
}

ColliderSet w7_colliders() {
  ColliderSet set;
  for (int k = 0; k < 64; ++k) set.add(rock(lattice(k, 64, 0.5f), 1.0f));
  for (int k = 0; k < 64; ++k) {
    Collider roof;
    const Vec3f centre = lattice(k, 64, 3.0f) + Vec3f(6.25f, 0.0f, 6.25f);
    roof.shape = SolidBox{centre, {1.5f, 0.2f, 1.0f}, Eigen::AngleAxisf(0.5f, Vec3f::UnitY()).toRotationMatrix()};
    roof.restitution = 0.4f;
    set.add(roof);
  }
  set.add(terrain());
  return set;
}

// With contact_budget > 0 the system keeps its impacts, that many a step.
void run(benchmark::State& state, ParticleModel model, std::size_t n, std::size_t contact_budget = 0) {
  ParticleSystem system({n, {}}, std::move(model));
  spawn_rain_block(system.pool(), n);
  if (contact_budget > 0) system.keep_contacts(contact_budget);
  arena().execute([&] { system.step(Integrator::euler, kStep); });  // warm-up sizes the scratch
  double impacts = 0.0;
  for (auto _ : state) {
    arena().execute([&] { system.step(Integrator::euler, kStep); });
    impacts += static_cast<double>(system.contacts().size() + system.contacts_dropped());
  }
  benchmark::DoNotOptimize(system.pool().column(Attribute::py));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
  state.counters["grid_cells"] = static_cast<double>(system.model().colliders.grid_cells());
  if (contact_budget > 0) state.counters["impacts_per_step"] = impacts / static_cast<double>(state.iterations());
}

void w7_colliders(benchmark::State& state) {
  ParticleModel model = w1_model();
  model.colliders = w7_colliders();
  run(state, std::move(model), static_cast<std::size_t>(state.range(0)));
}

// The W7 block after 720 steps (3 s), built once and copied into each run.
const std::vector<std::vector<float>>& settled_w7_block() {
  static const std::vector<std::vector<float>> columns = [] {
    ParticleModel model = w1_model();
    model.colliders = w7_colliders();
    model.rest_check_every = 8;
    ParticleSystem system({1'000'000, {}}, std::move(model));
    spawn_rain_block(system.pool(), 1'000'000);
    arena().execute([&] {
      for (int s = 0; s < 720; ++s) system.step(Integrator::euler, kStep);
    });
    std::vector<std::vector<float>> state;
    for (const Attribute a : kStateAttributes) {
      const float* column = system.pool().column(a);
      state.emplace_back(column, column + system.pool().alive());
    }
    return state;
  }();
  return columns;
}

void run_settled(benchmark::State& state, std::uint32_t rest_check_every) {
  ParticleModel model = w1_model();
  model.colliders = w7_colliders();
  model.rest_check_every = rest_check_every;
  const std::vector<std::vector<float>>& settled = settled_w7_block();
  ParticleSystem system({settled[0].size(), {}}, std::move(model));
  spawn_rain_block(system.pool(), settled[0].size());
  for (std::size_t k = 0; k < settled.size(); ++k) {
    std::copy(settled[k].begin(), settled[k].end(), system.pool().column(kStateAttributes[k]));
  }
  arena().execute([&] { system.step(Integrator::euler, kStep); });  // warm-up sizes the scratch
  for (auto _ : state) arena().execute([&] { system.step(Integrator::euler, kStep); });
  benchmark::DoNotOptimize(system.pool().column(Attribute::py));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * settled[0].size()));
  state.counters["rested_share"] = static_cast<double>(system.rested_particle_steps()) /
                                   static_cast<double>((state.iterations() + 1) * settled[0].size());
}

void w7_colliders_settled(benchmark::State& state) { run_settled(state, 0); }
void w7_colliders_resting(benchmark::State& state) { run_settled(state, 8); }

void w7_colliders_events(benchmark::State& state) {
  ParticleModel model = w1_model();
  model.colliders = w7_colliders();
  run(state, std::move(model), static_cast<std::size_t>(state.range(0)), 1024);
}

ColliderSet spheres(int count) {
  ColliderSet set;
  for (int k = 0; k < count; ++k) set.add(rock(lattice(k, count, 0.3f), 0.5f));
  return set;
}

void w7_broad_phase(benchmark::State& state) {
  ParticleModel model = w1_model();
  model.colliders = spheres(static_cast<int>(state.range(0)));
  run(state, std::move(model), 1'000'000);
}

void w7_grid_build(benchmark::State& state) {
  ColliderSet set = spheres(static_cast<int>(state.range(0)));
  Collider paddle = rock({0.0f, 1.0f, 0.0f}, 0.5f);
  paddle.velocity = {1.0f, 0.0f, 0.0f};  // one moving collider makes every step rebuild
  set.add(paddle);
  for (auto _ : state) set.advance(static_cast<float>(kStep));
  benchmark::DoNotOptimize(set.grid_cells());
}

ColliderSet level_set_rocks() {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "plume_w7_rock.vdb";
  test::write_sphere_level_set(file, "rock", {0.0f, 0.0f, 0.0f}, 4.0f, 0.1f);
  const auto rock_lattice = std::make_shared<const LevelSetLattice>(read_level_set(file, "rock"));
  std::filesystem::remove(file);
  ColliderSet set;
  for (int k = 0; k < 16; ++k) {
    LevelSet shape = LevelSet::at_rest(rock_lattice);
    shape.centre = lattice(k, 16, 0.0f);
    Collider c;
    c.shape = shape;
    c.restitution = 0.3f;
    c.friction = 0.4f;
    set.add(c);
  }
  return set;
}

void w7_sdf(benchmark::State& state) {
  ParticleModel model = w1_model();
  model.colliders = level_set_rocks();
  run(state, std::move(model), static_cast<std::size_t>(state.range(0)));
}

// The stretch of steps each benchmark times (above).
constexpr benchmark::IterationCount kFallingSteps = 120;
constexpr benchmark::IterationCount kSettledSteps = 60;

void register_w7() {
  benchmark::RegisterBenchmark("W7/colliders", w7_colliders)
      ->Arg(1'000'000)->Iterations(kFallingSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/colliders_settled", w7_colliders_settled)
      ->Arg(1'000'000)->Iterations(kSettledSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/colliders_resting", w7_colliders_resting)
      ->Arg(1'000'000)->Iterations(kSettledSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/colliders_events", w7_colliders_events)
      ->Arg(1'000'000)->Iterations(kFallingSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/sdf", w7_sdf)
      ->Arg(1'000'000)->Iterations(kFallingSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/broad_phase", w7_broad_phase)
      ->Arg(1)->Arg(64)->Arg(1024)->Iterations(kFallingSteps)->Unit(benchmark::kMillisecond)->UseRealTime();
  benchmark::RegisterBenchmark("W7/grid_build", w7_grid_build)->Arg(1)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
}

const int registered = (register_w7(), 0);

}  // namespace
}  // namespace plume::bench
