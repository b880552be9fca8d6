#pragma once
// A number in [-1, 1) from an integer (an integer hash's top 24 bits), for scattering the
// renderer tests' particles without a shared random stream.
#include <cstdint>

namespace plume::testing_support {

inline float scatter(std::uint32_t i) {
  i ^= i >> 16;
  i *= 0x7feb352du;
  i ^= i >> 15;
  i *= 0x846ca68bu;
  i ^= i >> 16;
  return static_cast<float>(i >> 8) / 8388608.0f - 1.0f;
}

}  // namespace plume::testing_support
