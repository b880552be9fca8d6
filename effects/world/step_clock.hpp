#pragma once
// How World::advance pays the host's time in fixed steps: the time owed is carried from
// call to call, whole steps are taken, at most `cap` a call (the whole steps beyond it are
// dropped, the fraction kept). One function, so that a reader of caches finds the step a
// render's frame ends on exactly as the World that rendered it did.
#include <cstddef>

namespace plume {

// Adds `frame_dt` to `pending` and returns the steps of `dt` to take now; `pending` keeps
// what is left over (less than dt) and `dropped` gains the time of steps beyond `cap`.
std::size_t pay_steps(double& pending, double& dropped, double frame_dt, double dt, std::size_t cap);

}  // namespace plume
