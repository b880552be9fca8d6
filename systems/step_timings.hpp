#pragma once
// Seconds spent in each phase of the particle step. The phases inside the chunked parallel
// pass are summed over threads (thread-seconds); the serial ones are wall time.
namespace plume {

struct StepTimings {
  double forces = 0.0;     // accumulating force fields and springs
  double interact = 0.0;   // the neighbour grid and the forces between particles (wall time)
  double integrate = 0.0;  // the solver's own arithmetic, around the force evaluations
  double collide = 0.0;    // classifying contacts and projecting out of planes
  double age = 0.0;        // ageing, kill marks and attributes over life
  double compact = 0.0;    // recording deaths and removing the dead (serial)

  StepTimings& operator+=(const StepTimings& o) noexcept {
    forces += o.forces;
    interact += o.interact;
    integrate += o.integrate;
    collide += o.collide;
    age += o.age;
    compact += o.compact;
    return *this;
  }
};

}  // namespace plume
