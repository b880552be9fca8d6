#pragma once
// Heap allocations counted for the "a step never allocates" checks: every operator new and
// every malloc (Eigen allocates with malloc) made by the test binary since it started.
// The binary links with --wrap=malloc; compare the count before and after the code tested.
#include <cstddef>

namespace plume::test_support {

std::size_t heap_allocations();

}  // namespace plume::test_support
