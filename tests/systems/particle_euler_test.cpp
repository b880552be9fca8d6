// The fused Euler and RK4 steps (systems/particle_euler.hpp, particle_rk4.hpp) against the
// generic solvers on the same ParticleOde: the fusion may only save memory traffic, never
// change a bit.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/integrators/explicit_euler.hpp"
#include "core/integrators/runge_kutta4.hpp"
#include "core/integrators/symplectic_euler.hpp"
#include "systems/particle_euler.hpp"
#include "systems/particle_rk4.hpp"

namespace plume {
namespace {

constexpr std::size_t kCount = 301;  // not a multiple of any vector width
constexpr double kStep = 1.0 / 240.0;

// Six state columns, inverse masses (some 0: pinned), masses and force accumulators.
struct Particles {
  std::vector<float> columns[6], inverse_mass, mass, f[3];

  Particles() {
    for (auto& c : columns) c.resize(kCount);
    inverse_mass.resize(kCount);
    mass.resize(kCount);
    for (auto& c : f) c.resize(kCount);
    for (std::size_t i = 0; i < kCount; ++i) {
      const auto k = static_cast<float>(i);
      for (std::size_t c = 0; c < 6; ++c) columns[c][i] = 0.37f * k * static_cast<float>(c + 1) - 20.0f;
      inverse_mass[i] = i % 13 == 0 ? 0.0f : 1.0f / (1.0f + 0.01f * k);
      mass[i] = inverse_mass[i] > 0.0f ? 1.0f / inverse_mass[i] : 0.0f;
    }
  }

  ParticleOde<SerialExecutor> ode(const ParticleModel& model) {
    const ParticleSpan span{kCount, columns[0].data(), columns[1].data(), columns[2].data(),
                            columns[3].data(), columns[4].data(), columns[5].data()};
    return {model, span, inverse_mass.data(), ForceScratch{mass.data(), {f[0].data(), f[1].data(), f[2].data()}}, 0.5, 0};
  }

  [[nodiscard]] bool same_bits(const Particles& other) const {
    for (std::size_t c = 0; c < 6; ++c) {
      if (std::memcmp(columns[c].data(), other.columns[c].data(), kCount * sizeof(float)) != 0) return false;
    }
    return true;
  }
};

ParticleModel every_field() {
  ParticleModel model;
  model.forces = {Gravity{{0.0f, -9.81f, 0.0f}}, Drag{0.3f}, Wind{{2.0f, 0.0f, 1.0f}, 0.2f, 0.5f, 0.7f},
                  Vortex{}, Attractor{{1.0f, 2.0f, 3.0f}, -2.0f, 0.5f}, CurlNoise{}};
  return model;
}

TEST(ParticleEuler, FusedStepsMatchTheGenericSolversBitForBit) {
  const ParticleModel model = every_field();
  for (bool symplectic : {false, true}) {
    Particles generic, fused;
    SolverWorkspace<ColumnState<float>> workspace;
    auto generic_ode = generic.ode(model);
    auto fused_ode = fused.ode(model);
    for (int step = 0; step < 5; ++step) {
      if (symplectic) {
        symplectic_euler_step(generic_ode, kStep, workspace);
      } else {
        explicit_euler_step(generic_ode, kStep, workspace);
      }
      fused_particle_euler_step(fused_ode, symplectic, kStep);
      ASSERT_TRUE(generic.same_bits(fused)) << (symplectic ? "symplectic " : "explicit ") << "step " << step;
      EXPECT_EQ(generic_ode.time(), fused_ode.time());
    }
  }
}

TEST(ParticleRk4, TheFusedStepMatchesTheGenericSolverBitForBit) {
  const ParticleModel model = every_field();
  Particles generic, fused;
  SolverWorkspace<ColumnState<float>> generic_workspace, fused_workspace;
  auto generic_ode = generic.ode(model);
  auto fused_ode = fused.ode(model);
  for (int step = 0; step < 5; ++step) {
    runge_kutta4_step(generic_ode, kStep, generic_workspace);
    fused_particle_rk4_step(fused_ode, kStep, fused_workspace);
    ASSERT_TRUE(generic.same_bits(fused)) << "step " << step;
    EXPECT_EQ(generic_ode.time(), fused_ode.time());
  }
}

}  // namespace
}  // namespace plume
