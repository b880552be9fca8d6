#pragma once
// The lecture's modular solver interface. A system knows its dimension, hands out and takes
// back its state, keeps its time, and evaluates dx/dt at its current state and time.
// Solvers are written once against this and never see what the state means.
//
// Each system also names the Algebra that does arithmetic on its State (see
// eigen_algebra.hpp and column_algebra.hpp): that is how one solver steps a flat double
// vector and a float particle pool alike.
//
// A second-order system (x' = v, v' = a) stores positions and velocities as two equal
// halves of its state, so that the symplectic solvers can kick and drift them apart.
#include <concepts>
#include <cstddef>

namespace plume {

// A half of a second-order state, or the whole of any state.
enum class Part { all, position, velocity };

template <class S>
concept OdeSystem = requires(S& s, const S& cs, typename S::State& x,
                             const typename S::State& cx, double t) {
  typename S::State;
  typename S::Algebra;
  { cs.dimension() } -> std::convertible_to<std::size_t>;
  { cs.time() } -> std::convertible_to<double>;
  s.set_time(t);
  s.get_state(x);
  s.set_state(cx);
  s.derivative(x);  // writes dx/dt at the current state and time into its argument
};

template <class S>
concept SecondOrderSystem = OdeSystem<S> && S::second_order;

// A system whose current state already sits in memory as a State (a particle pool's
// columns) may hand it out: a solver that needs no copy of the step's start (Euler,
// symplectic Euler) then updates it in place, instead of a get_state copy out and a
// set_state copy back that would double the step's traffic.
template <class S>
concept InPlaceSystem = OdeSystem<S> && requires(S& s) {
  { s.state() } -> std::same_as<typename S::State&>;
};

}  // namespace plume
