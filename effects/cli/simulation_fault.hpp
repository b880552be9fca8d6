#pragma once
// A run the numerical guard stopped: `plume simulate` and `plume render` fail with it (exit
// status 3) as soon as a step stops an effect, naming the effect, particle, step and cause,
// and leave no output under its final name.
#include <cstddef>
#include <stdexcept>

#include <plume/world.hpp>

namespace plume::cli {

class SimulationFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SimulationFault for the first fault after the first `seen` that stopped its effect;
// faults that only removed particles are left for the summary. Sets seen to their count.
void stop_on_fault(const World& world, std::size_t& seen);

}  // namespace plume::cli
