#include "systems/spring_mesh.hpp"

namespace plume {

void SpringMesh::connect(std::uint32_t a, std::uint32_t b, SpringClass c, const SpringParameters& p) {
  springs.push_back({a, b, (positions[a] - positions[b]).norm(), p.stiffness, p.damping});
  classes.push_back(c);
}

ParticleSystem make_spring_system(const SpringMesh& mesh, ParticleModel model, const Vec3f& velocity) {
  const std::size_t n = mesh.positions.size();
  model.springs = SpringSet(mesh.springs, n);
  ParticleSystem system({n, {}}, std::move(model));
  ParticlePool& pool = system.pool();
  pool.spawn(n);
  for (std::size_t i = 0; i < n; ++i) {
    pool.column(Attribute::px)[i] = mesh.positions[i].x();
    pool.column(Attribute::py)[i] = mesh.positions[i].y();
    pool.column(Attribute::pz)[i] = mesh.positions[i].z();
    pool.column(Attribute::inverse_mass)[i] = mesh.inverse_mass[i];
    const Vec3f v = mesh.inverse_mass[i] > 0.0f ? velocity : Vec3f::Zero();
    pool.column(Attribute::vx)[i] = v.x();
    pool.column(Attribute::vy)[i] = v.y();
    pool.column(Attribute::vz)[i] = v.z();
  }
  return system;
}

}  // namespace plume
