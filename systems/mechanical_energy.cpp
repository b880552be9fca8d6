#include "systems/mechanical_energy.hpp"

#include <cmath>

namespace plume {

EnergyBreakdown mechanical_energy(const ParticleSystem& system) {
  const ParticlePool& pool = system.pool();
  const float* x[3] = {pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz)};
  const float* v[3] = {pool.column(Attribute::vx), pool.column(Attribute::vy), pool.column(Attribute::vz)};
  const float* inverse_mass = pool.column(Attribute::inverse_mass);
  Vec3 g = Vec3::Zero();
  for (const ForceField& f : system.model().forces) {
    if (const auto* gravity = std::get_if<Gravity>(&f)) g += gravity->g.cast<double>();
  }
  EnergyBreakdown e;
  for (std::size_t i = 0; i < pool.alive(); ++i) {
    if (!(inverse_mass[i] > 0.0f)) continue;  // pinned: no motion, and no work done on it
    const double m = 1.0 / inverse_mass[i];
    const Vec3 xi(x[0][i], x[1][i], x[2][i]), vi(v[0][i], v[1][i], v[2][i]);
    e.kinetic += 0.5 * m * vi.squaredNorm();
    e.gravity -= m * g.dot(xi);
  }
  for (const DampedSpring& s : system.model().springs.springs()) {
    const Vec3 l(x[0][s.a] - x[0][s.b], x[1][s.a] - x[1][s.b], x[2][s.a] - x[2][s.b]);
    const double extension = l.norm() - s.rest_length;
    e.springs += 0.5 * s.stiffness * extension * extension;
  }
  return e;
}

double max_spring_stretch(const ParticleSystem& system) {
  const ParticlePool& pool = system.pool();
  const float* x[3] = {pool.column(Attribute::px), pool.column(Attribute::py), pool.column(Attribute::pz)};
  double worst = 0.0;
  for (const DampedSpring& s : system.model().springs.springs()) {
    if (!(s.rest_length > 0.0f)) continue;
    const Vec3 l(x[0][s.a] - x[0][s.b], x[1][s.a] - x[1][s.b], x[2][s.a] - x[2][s.b]);
    const double stretch = l.norm() / s.rest_length;
    if (!(stretch <= worst)) worst = stretch;  // a NaN stretch is kept, so it is seen
  }
  return worst;
}

bool state_is_finite(const ParticlePool& pool) {
  for (Attribute a : kStateAttributes) {
    const float* c = pool.column(a);
    for (std::size_t i = 0; i < pool.alive(); ++i) {
      if (!std::isfinite(c[i])) return false;
    }
  }
  return true;
}

}  // namespace plume
