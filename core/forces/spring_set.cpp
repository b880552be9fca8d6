#include "core/forces/spring_set.hpp"

#include <stdexcept>
#include <string>

namespace plume {

SpringSet::SpringSet(std::vector<DampedSpring> springs, std::size_t particles)
    : springs_(std::move(springs)), first_(particles + 1, 0) {
  for (std::size_t s = 0; s < springs_.size(); ++s) {
    const auto& spring = springs_[s];
    if (spring.a >= particles || spring.b >= particles || spring.a == spring.b) {
      throw std::invalid_argument("spring " + std::to_string(s) + " joins particles " +
                                  std::to_string(spring.a) + " and " + std::to_string(spring.b) +
                                  ", but there are " + std::to_string(particles) +
                                  " particles and the ends must differ");
    }
    ++first_[spring.a + 1];
    ++first_[spring.b + 1];
  }
  for (std::size_t i = 0; i < particles; ++i) first_[i + 1] += first_[i];
  incident_.resize(first_[particles]);
  std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
  for (std::size_t s = 0; s < springs_.size(); ++s) {
    incident_[fill[springs_[s].a]++] = static_cast<std::uint32_t>(2 * s);
    incident_[fill[springs_[s].b]++] = static_cast<std::uint32_t>(2 * s + 1);
  }
}

void SpringSet::accumulate(std::size_t begin, std::size_t end, const float* const x[3],
                           const float* const v[3], float* const f[3]) const {
  const auto at = [](const float* const c[3], std::uint32_t i) { return Vec3f(c[0][i], c[1][i], c[2][i]); };
  for (std::size_t i = begin; i < end; ++i) {
    Vec3f total = Vec3f::Zero();
    for (std::uint32_t k = first_[i]; k < first_[i + 1]; ++k) {
      const DampedSpring& s = springs_[incident_[k] / 2];
      const Vec3f fa = spring_force(s, at(x, s.a), at(x, s.b), at(v, s.a), at(v, s.b));
      total += (incident_[k] & 1u) ? Vec3f(-fa) : fa;
    }
    f[0][i] += total.x();
    f[1][i] += total.y();
    f[2][i] += total.z();
  }
}

}  // namespace plume
