#include "systems/fluid/sph_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parallel.hpp"

namespace plume {
namespace {

// Particles along one axis of the block: the cells of width s that fit in [min, max), with
// a thousandth of a cell to spare for a block given in decimals (1 / 0.1f is 9.9999999).
double axis_count(float lo, float hi, float s) { return std::floor((static_cast<double>(hi) - lo) / s + 1e-3); }

// The acoustic Courant number: 0.3 of a smoothing length per sound crossing.
constexpr double kCourant = 0.3;

// The kernel's sum over a cubic lattice of spacing h, the particle itself included: what one
// particle's mass must be divided into for the lattice to sit at rest density.
float lattice_sum(const CubicSplineKernel& w) {
  float sum = 0.0f;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      for (int k = -2; k <= 2; ++k) sum += w.value(w.h * std::sqrt(static_cast<float>(i * i + j * j + k * k)));
    }
  }
  return sum;
}

// x - 2 (x . n) n: a displacement or a velocity seen in the mirror of normal n.
struct Reflection {
  float nx, ny, nz;
  void apply(float& x, float& y, float& z) const {
    const float d = 2.0f * (x * nx + y * ny + z * nz);
    x -= d * nx;
    y -= d * ny;
    z -= d * nz;
  }
};

}  // namespace

std::size_t fluid_particle_count(const FluidParameters& p) {
  if (!(p.spacing > 0.0f) || !std::isfinite(p.spacing)) throw std::invalid_argument("spacing must be positive");
  double count = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (!(p.block_min[a] < p.block_max[a])) {
      throw std::invalid_argument("the block's min must be below its max on every axis");
    }
    count *= axis_count(p.block_min[a], p.block_max[a], p.spacing);
  }
  if (count > kMaxFluidParticles) {
    throw std::invalid_argument("a spacing of " + std::to_string(p.spacing) + " fills the block with " +
                                std::to_string(count) + " particles, more than the " +
                                std::to_string(static_cast<std::size_t>(kMaxFluidParticles)) + " a fluid may hold");
  }
  if (count < 1.0) throw std::invalid_argument("the block is thinner than one spacing");
  return static_cast<std::size_t>(count);
}

SphFluid::SphFluid(const FluidParameters& parameters, std::vector<Plane> planes, std::size_t capacity)
    : parameters_(parameters), planes_(std::move(planes)), kernel_{parameters.spacing} {
  const FluidParameters& p = parameters_;
  fluid_particle_count(p);
  if (!(p.rest_density > 0.0f)) throw std::invalid_argument("rest_density must be positive");
  if (!(p.viscosity >= 0.0f) || !(p.artificial_viscosity >= 0.0f)) throw std::invalid_argument("viscosity must be >= 0");
  if (!(p.sound_speed >= 0.0f)) throw std::invalid_argument("sound_speed must be >= 0");
  const float g = p.gravity.norm();
  const Vec3f down = g > 0.0f ? Vec3f(p.gravity / g) : Vec3f(0.0f, -1.0f, 0.0f);
  // The block's extent along gravity: the deepest the fluid starts, and the fastest it falls.
  const Vec3f extent = p.block_max - p.block_min;
  const float height = std::abs(extent.dot(down));
  sound_speed_ = p.sound_speed > 0.0f ? p.sound_speed : std::max(10.0f * std::sqrt(2.0f * g * height), 1.0f);
  stiffness_ = p.rest_density * sound_speed_ * sound_speed_ / 7.0f;
  mass_ = p.rest_density / lattice_sum(kernel_);
  const double h = kernel_.h;
  max_step_ = kCourant * h / sound_speed_;
  if (p.viscosity > 0.0f) max_step_ = std::min(max_step_, 0.125 * h * h * p.rest_density / p.viscosity);
  if (g > 0.0f) max_step_ = std::min(max_step_, 0.25 * std::sqrt(h / g));

  grid_.reserve(capacity);
  for (auto* buffer : {&density_, &pressure_, &ax_, &ay_, &az_}) buffer->reset(capacity);
  pairs_.reset(capacity);
}

// The block's particles, x fastest, at the centres of its spacing^3 cells.
void SphFluid::fill(ParticlePool& pool) const {
  const FluidParameters& p = parameters_;
  const std::size_t n = fluid_particle_count(p);
  const auto nx = static_cast<std::size_t>(axis_count(p.block_min.x(), p.block_max.x(), p.spacing));
  const auto ny = static_cast<std::size_t>(axis_count(p.block_min.y(), p.block_max.y(), p.spacing));
  const SpawnRange range = pool.spawn(n);
  for (std::size_t k = 0; k < range.count; ++k) {
    const std::size_t c[3] = {k % nx, (k / nx) % ny, k / (nx * ny)};
    const std::size_t i = range.first + k;
    pool.column(Attribute::px)[i] = p.block_min.x() + p.spacing * (static_cast<float>(c[0]) + 0.5f);
    pool.column(Attribute::py)[i] = p.block_min.y() + p.spacing * (static_cast<float>(c[1]) + 0.5f);
    pool.column(Attribute::pz)[i] = p.block_min.z() + p.spacing * (static_cast<float>(c[2]) + 0.5f);
    pool.column(Attribute::inverse_mass)[i] = 1.0f / mass_;
  }
}

int SphFluid::substeps(double h) const noexcept { return std::max(1, static_cast<int>(std::ceil(h / max_step_))); }

std::size_t SphFluid::last_pairs() const noexcept {
  std::size_t sum = 0;
  for (std::size_t i = 0; i < n_; ++i) sum += pairs_[i];
  return sum;
}

void SphFluid::step(ParticlePool& pool, double h) {
  const int n = substeps(h);
  const auto dt = static_cast<float>(h / n);
  for (int s = 0; s < n; ++s) substep(pool, dt);
}

void SphFluid::substep(ParticlePool& pool, float dt) {
  n_ = pool.alive();
  if (n_ == 0) return;
  grid_.build({n_, pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz)},
              kernel_.support());
  find_density(pool);
  find_acceleration(pool);
  advance(pool, dt);
}

template <class Visit>
void SphFluid::for_each_image(const ParticlePool& pool, std::size_t i, Visit&& visit) const {
  const float* x = pool.column(Attribute::px);
  const float* y = pool.column(Attribute::py);
  const float* z = pool.column(Attribute::pz);
  const float* vx = pool.column(Attribute::vx);
  const float* vy = pool.column(Attribute::vy);
  const float* vz = pool.column(Attribute::vz);
  const float support = kernel_.support();
  for (const Plane& plane : planes_) {
    const Reflection mirror{plane.normal.x(), plane.normal.y(), plane.normal.z()};
    const float s = (x[i] - plane.point.x()) * mirror.nx + (y[i] - plane.point.y()) * mirror.ny +
                    (z[i] - plane.point.z()) * mirror.nz;
    if (!(s < support)) continue;
    // i's image; the image of j near it is as far from i as j is from i's image, mirrored.
    const float mx = x[i] - 2.0f * s * mirror.nx, my = y[i] - 2.0f * s * mirror.ny, mz = z[i] - 2.0f * s * mirror.nz;
    grid_.for_each_near(mx, my, mz, [&](std::size_t j, float dx, float dy, float dz, float r2) {
      float ux = vx[j], uy = vy[j], uz = vz[j];
      mirror.apply(dx, dy, dz);
      mirror.apply(ux, uy, uz);
      visit(j, dx, dy, dz, r2, ux, uy, uz);
    });
  }
}

// rho_i = sum_j m W(r_ij) over the particle itself, its neighbours and their images; then the
// Tait pressure.
void SphFluid::find_density(const ParticlePool& pool) {
  const float m = mass_, rho0 = parameters_.rest_density, b = stiffness_;
  const float self = kernel_.value(0.0f);
  grid_.for_each_particle([&](std::size_t i, std::size_t slot) {
    float sum = self;
    std::uint32_t met = 0;
    grid_.for_each_neighbour(slot, [&](std::size_t, float, float, float, float r2) {
      sum += kernel_.value(std::sqrt(r2));
      ++met;
    });
    for_each_image(pool, i, [&](std::size_t, float, float, float, float r2, float, float, float) {
      sum += kernel_.value(std::sqrt(r2));
    });
    const float rho = m * sum;
    const float ratio = rho / rho0, r2 = ratio * ratio, r4 = r2 * r2;
    density_[i] = rho;
    pressure_[i] = std::max(0.0f, b * (r4 * r2 * ratio - 1.0f));
    pairs_[i] = met;
  });
}

// a_i = g + sum over neighbours and images of the pressure, artificial viscosity and laminar
// viscosity terms (the header's formulas), with d = x_j - x_i = -x_ij.
void SphFluid::find_acceleration(const ParticlePool& pool) {
  const float* vx = pool.column(Attribute::vx);
  const float* vy = pool.column(Attribute::vy);
  const float* vz = pool.column(Attribute::vz);
  const float m = mass_, h = kernel_.h, eta2 = 0.01f * h * h;
  const float alpha_ch = parameters_.artificial_viscosity * sound_speed_ * h, two_mu = 2.0f * parameters_.viscosity;
  const float gx = parameters_.gravity.x(), gy = parameters_.gravity.y(), gz = parameters_.gravity.z();
  grid_.for_each_particle([&](std::size_t i, std::size_t slot) {
    const float rho_i = density_[i], pi = pressure_[i] / (rho_i * rho_i);
    float ax = gx, ay = gy, az = gz;
    // One pair's terms: j at displacement d from i, moving at u.
    const auto add = [&](std::size_t j, float dx, float dy, float dz, float r2, float ux, float uy, float uz) {
      if (r2 == 0.0f) return;  // no direction: the kernel's slope is 0 there anyway
      const float r = std::sqrt(r2), slope_over_r = kernel_.slope(r) / r;
      const float rho_j = density_[j];
      const float wx = vx[i] - ux, wy = vy[i] - uy, wz = vz[i] - uz;  // v_ij
      const float vr = -(wx * dx + wy * dy + wz * dz);                // v_ij . x_ij
      const float viscous_pi = vr < 0.0f ? -alpha_ch * (vr / (r2 + eta2)) / (0.5f * (rho_i + rho_j)) : 0.0f;
      // -m (P_i + P_j + Pi) grad_i W, with grad_i W = -d W'/r.
      const float push = m * (pi + pressure_[j] / (rho_j * rho_j) + viscous_pi) * slope_over_r;
      // m 2 mu / (rho_i rho_j) (x_ij . grad_i W) / (r^2 + eta^2) v_ij, with x_ij . grad_i W = r W'.
      const float drag = m * two_mu / (rho_i * rho_j) * (r * kernel_.slope(r)) / (r2 + eta2);
      ax += push * dx + drag * wx;
      ay += push * dy + drag * wy;
      az += push * dz + drag * wz;
    };
    grid_.for_each_neighbour(slot, [&](std::size_t j, float dx, float dy, float dz, float r2) {
      add(j, dx, dy, dz, r2, vx[j], vy[j], vz[j]);
    });
    for_each_image(pool, i, add);
    ax_[i] = ax;
    ay_[i] = ay;
    az_[i] = az;
  });
}

// Kick, drift, and back in front of every plane with no normal velocity into it.
void SphFluid::advance(ParticlePool& pool, float dt) {
  float* x = pool.column(Attribute::px);
  float* y = pool.column(Attribute::py);
  float* z = pool.column(Attribute::pz);
  float* vx = pool.column(Attribute::vx);
  float* vy = pool.column(Attribute::vy);
  float* vz = pool.column(Attribute::vz);
  parallel_blocks(pool.alive(), kStreamGrain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      vx[i] += dt * ax_[i];
      vy[i] += dt * ay_[i];
      vz[i] += dt * az_[i];
      x[i] += dt * vx[i];
      y[i] += dt * vy[i];
      z[i] += dt * vz[i];
      for (const Plane& plane : planes_) {
        const float nx = plane.normal.x(), ny = plane.normal.y(), nz = plane.normal.z();
        const float s = (x[i] - plane.point.x()) * nx + (y[i] - plane.point.y()) * ny + (z[i] - plane.point.z()) * nz;
        if (s < 0.0f) {
          x[i] -= s * nx;
          y[i] -= s * ny;
          z[i] -= s * nz;
          const float vn = vx[i] * nx + vy[i] * ny + vz[i] * nz;
          if (vn < 0.0f) {
            vx[i] -= vn * nx;
            vy[i] -= vn * ny;
            vz[i] -= vn * nz;
          }
        }
      }
    }
  });
}

}  // namespace plume
