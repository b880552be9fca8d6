#pragma once
// A spring-mass mesh: particles, their masses (0 inverse mass pins one), and damped springs
// of named classes. Cloth and jello generators make one; make_spring_system() turns it into
// a ParticleSystem on the coupled (spring) path.
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/forces/damped_spring.hpp"
#include "core/vec3.hpp"
#include "systems/particle_system.hpp"

namespace plume {

// Why a spring is there: stretch resists pulling along rows and columns (structural),
// shear resists skewing along diagonals, bend resists folding across two cells.
enum class SpringClass : std::uint8_t { stretch, shear, bend };
inline constexpr int kSpringClassCount = 3;

constexpr std::string_view name(SpringClass c) {
  switch (c) {
    case SpringClass::stretch: return "stretch";
    case SpringClass::shear: return "shear";
    case SpringClass::bend: return "bend";
  }
  return "?";
}

// Stiffness and damping of one class of springs.
struct SpringParameters {
  float stiffness = 0.0f;  // k_s, N/m
  float damping = 0.0f;    // k_d, N s/m
};

struct SpringMesh {
  std::vector<Vec3f> positions;
  std::vector<float> inverse_mass;
  std::vector<DampedSpring> springs;
  std::vector<SpringClass> classes;  // one per spring

  // Adds a spring between a and b at rest at their current distance.
  void connect(std::uint32_t a, std::uint32_t b, SpringClass c, const SpringParameters& p);
};

// A ParticleSystem over the mesh, with `model`'s forces and planes and the mesh's springs;
// every free particle starts at `velocity`, pinned ones at rest.
ParticleSystem make_spring_system(const SpringMesh& mesh, ParticleModel model, const Vec3f& velocity = Vec3f::Zero());

}  // namespace plume
