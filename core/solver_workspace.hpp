#pragma once
// The scratch states a solver needs (stage derivatives, trial states), kept between steps
// so that stepping never allocates once the first step has sized them.
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace plume {

template <class State>
class SolverWorkspace {
 public:
  // The i-th scratch state, sized to the system's dimension. Allocates only on first use
  // or when the system grew.
  template <class System>
  State& state(std::size_t i, const System& system) {
    if (i >= states_.size()) grow(i + 1);
    State& s = *states_[i];
    System::Algebra::resize(s, system.dimension());
    return s;
  }

  // The scratch states [first, first + count) as a span of pointers, for the algebra's
  // combinations of a number of states known only at run time (Butcher tableau stages).
  // Valid until the next call; allocates only when the span grows.
  template <class System>
  std::span<const State* const> states(std::size_t first, std::size_t count, const System& system) {
    if (pointers_.size() < first + count) pointers_.resize(first + count);
    for (std::size_t i = first; i < first + count; ++i) pointers_[i] = &state(i, system);
    return {pointers_.data() + first, count};
  }

  // Scratch beyond states that a solver keeps between steps (an implicit solver's matrices
  // and factorisations), made on first use. A workspace serves one solver at a time: asking
  // for another kind of scratch replaces it.
  template <class Scratch>
  Scratch& solver_scratch() {
    if (scratch_kind_ != &kScratchKind<Scratch>) {
      scratch_ = ScratchPointer(new Scratch(), [](void* p) { delete static_cast<Scratch*>(p); });
      scratch_kind_ = &kScratchKind<Scratch>;
    }
    return *static_cast<Scratch*>(scratch_.get());
  }

 private:
  // Out of line, so that state() stays small enough to inline into every stage of a step.
  [[gnu::noinline]] void grow(std::size_t count) {
    while (states_.size() < count) states_.push_back(std::make_unique<State>());
  }

  using ScratchPointer = std::unique_ptr<void, void (*)(void*)>;
  // One address per scratch type: what solver_scratch() compares to know what it holds.
  template <class Scratch>
  static constexpr char kScratchKind = 0;

  std::vector<std::unique_ptr<State>> states_;  // each state stays where it is as the list grows
  std::vector<const State*> pointers_;
  ScratchPointer scratch_{nullptr, [](void*) {}};
  const void* scratch_kind_ = nullptr;
};

}  // namespace plume
