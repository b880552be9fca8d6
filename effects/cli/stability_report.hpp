#pragma once
// What `plume simulate --report-every K` prints: at steps 0, K, 2K, ..., one line per effect
// that holds particles, saying whether its step stays physical:
//   step        time  effect            max_stretch         energy_J  finite
//   60             1  banner                 1.0421     -2.73413e+01  yes
// max_stretch is the largest spring length over rest length ("-" without springs; Provot's
// bound for cloth is 1.1), energy_J the mechanical energy (kinetic + gravity + springs,
// systems/mechanical_energy.hpp), finite whether every position and velocity is a finite
// number. After the run, an effect that blew up (a state not finite, or a spring beyond
// kBlownStretch times its rest length) is named with the first reported step it was seen at.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

#include <plume/world.hpp>

namespace plume::cli {

// No spring of a cloth, jello or chain that still holds together is ten times its rest length.
inline constexpr double kBlownStretch = 10.0;

class StabilityReport {
 public:
  // Writes the header line.
  StabilityReport(std::FILE* out, const World& world);

  // One line per effect with particles, at the world's current step.
  void write(const World& world);
  // The effects that blew up, one line each.
  void finish(const World& world);

 private:
  std::FILE* out_;
  struct BlowUp {
    std::uint64_t step = 0;
    bool finite = true;
    double stretch = 0.0;
  };
  std::vector<std::optional<BlowUp>> first_blow_up_;  // per effect
};

}  // namespace plume::cli
