#pragma once
// What a World does when its numerical guard (systems/numerical_guard.hpp) finds a particle
// whose state is not finite or has run away, chosen by a scene's "guard":
//   "guard": {"on_fault": "remove", "max_position": 1e5, "max_speed": 1e4}
// The faults it reports are the public NumericalFault (plume/numerical_fault.hpp).
#include <plume/numerical_fault.hpp>

#include "systems/numerical_guard.hpp"

namespace plume {

struct FaultPolicy {
  FaultAction on_fault = FaultAction::stop;
  GuardLimits limits;
};

}  // namespace plume
