// W1 rain stepped by the peers Plume is compared with, on the same particles, forces, ground
// and dt as W1/<integrator>/N (w1_rain_bench.cpp), side by side in one run:
//
//   W1/odeint_euler/N, W1/odeint_rk4/N: Boost.Odeint's euler and runge_kutta4 steppers over
//     one flat std::vector<float> holding every particle's (x, v) interleaved, with its
//     default range algebra (one thread, as Odeint runs without OpenMP), followed by the
//     same ground-plane projection loop.
//   W1/textbook/N: the lecture's code fragment: an array of particle structs, and an Euler
//     step that gets the state into one array, evaluates the derivative into another
//     (clear forces, compute forces, gather), scales and adds them, and sets the state back;
//     one thread.
#include <benchmark/benchmark.h>

#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <cstddef>
#include <vector>

#include "bench/w1_interleaved_rain.hpp"

namespace plume::bench {
namespace {

// The ground plane after a step (rain_ground_contact), over particles whose y lie `stride`
// floats apart, each vy `to_vy` floats after its y.
void collide_with_ground(float* y, std::size_t n, std::size_t stride, std::size_t to_vy, const float* y_before) {
  for (std::size_t i = 0; i < n; ++i) {
    rain_ground_contact(y[i * stride], y[i * stride + to_vy], y_before[i]);
  }
}

// dx/dt = v, dv/dt = g - k v for unit masses, as Odeint's system function.
struct RainOde {
  void operator()(const std::vector<float>& s, std::vector<float>& ds, double /*t*/) const {
    const std::size_t n = s.size() / 6;
    for (std::size_t i = 0; i < n; ++i) rain_derivative(&s[6 * i], &ds[6 * i]);
  }
};

template <class Stepper>
void w1_odeint(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<float> s = interleaved_rain_state(n);
  std::vector<float> y_before(n);
  Stepper stepper;
  double t = 0.0;
  const auto step = [&] {
    for (std::size_t i = 0; i < n; ++i) y_before[i] = s[6 * i + 1];
    stepper.do_step(RainOde{}, s, t, kRainStep);
    t += kRainStep;
    collide_with_ground(s.data() + 1, n, 6, 3, y_before.data());
  };
  step();  // warm-up sizes the stepper's own states
  for (auto _ : state) step();
  benchmark::DoNotOptimize(s.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

// The lecture's particle and particle system.
struct TextbookParticle {
  float m;
  float x[3];
  float v[3];
  float f[3];
};

struct TextbookSystem {
  std::vector<TextbookParticle> p;
  float t = 0.0f;

  [[nodiscard]] std::size_t dims() const { return 6 * p.size(); }
  void get_state(float* dst) const {
    for (const TextbookParticle& q : p) {
      for (int k = 0; k < 3; ++k) *dst++ = q.x[k];
      for (int k = 0; k < 3; ++k) *dst++ = q.v[k];
    }
  }
  void set_state(const float* src) {
    for (TextbookParticle& q : p) {
      for (int k = 0; k < 3; ++k) q.x[k] = *src++;
      for (int k = 0; k < 3; ++k) q.v[k] = *src++;
    }
  }
  void derivative(float* dst) {
    for (TextbookParticle& q : p) q.f[0] = q.f[1] = q.f[2] = 0.0f;  // clear forces
    for (TextbookParticle& q : p) {                                  // compute forces
      q.f[1] += q.m * kRainGravity;
      for (int k = 0; k < 3; ++k) q.f[k] += -kRainDrag * q.v[k];
    }
    for (const TextbookParticle& q : p) {  // gather: xdot = v, vdot = f/m
      for (int k = 0; k < 3; ++k) *dst++ = q.v[k];
      for (int k = 0; k < 3; ++k) *dst++ = q.f[k] / q.m;
    }
  }
};

void w1_textbook(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<float> initial = interleaved_rain_state(n);
  TextbookSystem system;
  system.p.resize(n, TextbookParticle{1.0f, {}, {}, {}});
  system.set_state(initial.data());
  std::vector<float> temp1(system.dims()), temp2(system.dims()), y_before(n);
  const float h = static_cast<float>(kRainStep);
  const auto euler_step = [&] {
    for (std::size_t i = 0; i < n; ++i) y_before[i] = system.p[i].x[1];
    system.derivative(temp1.data());
    for (float& d : temp1) d *= h;  // scale the derivative by the step
    system.get_state(temp2.data());
    for (std::size_t i = 0; i < temp2.size(); ++i) temp2[i] += temp1[i];
    system.set_state(temp2.data());
    system.t += h;
    collide_with_ground(&system.p[0].x[1], n, sizeof(TextbookParticle) / sizeof(float), 3, y_before.data());
  };
  euler_step();
  for (auto _ : state) euler_step();
  benchmark::DoNotOptimize(system.p.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void register_peers() {
  using State = std::vector<float>;
  namespace odeint = boost::numeric::odeint;
  const auto sizes = [](benchmark::internal::Benchmark* b) {
    b->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
  };
  sizes(benchmark::RegisterBenchmark("W1/odeint_euler", w1_odeint<odeint::euler<State, float, State, double>>));
  sizes(benchmark::RegisterBenchmark("W1/odeint_rk4", w1_odeint<odeint::runge_kutta4<State, float, State, double>>));
  sizes(benchmark::RegisterBenchmark("W1/textbook", w1_textbook));
}

const int registered = (register_peers(), 0);

}  // namespace
}  // namespace plume::bench
