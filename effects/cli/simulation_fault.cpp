#include "effects/cli/simulation_fault.hpp"

namespace plume::cli {

void stop_on_fault(const World& world, std::size_t& seen) {
  const auto faults = world.faults();
  for (std::size_t i = seen; i < faults.size(); ++i) {
    if (faults[i].action == FaultAction::stop) throw SimulationFault(describe(faults[i]));
  }
  seen = faults.size();
}

}  // namespace plume::cli
