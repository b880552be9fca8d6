#pragma once
#include <cmath>

namespace plume {

// The larger of m and q, or NaN once either is NaN. std::max drops a NaN that comes second;
// a norm built on this one is NaN for a state holding a NaN, so the step that made it fails
// every "error <= 1" test and is rejected.
inline double max_or_nan(double m, double q) { return std::isnan(m) || q <= m ? m : q; }

}  // namespace plume
