#pragma once
// The state of a set of particles as six float columns: x, y, z, vx, vy, vz. Columns 0-2
// are the position half of the second-order state, 3-5 the velocity half. Capacity is set
// once; size() may shrink and grow within it without allocating, so one workspace serves
// every chunk of a pool. A view (ColumnState::view) owns nothing: its columns are someone
// else's, a pool's, which is how a solver updates a pool's particles in place.
#include <array>
#include <cstddef>

#include "core/aligned_buffer.hpp"
#include "core/ode_system.hpp"

namespace plume {

template <class Scalar>
class ColumnState {
 public:
  static constexpr std::size_t kColumns = 6;

  ColumnState() = default;
  explicit ColumnState(std::size_t particles) { resize(particles); }

  // The n particles whose columns are `columns`; never resized.
  static ColumnState view(const std::array<Scalar*, kColumns>& columns, std::size_t n) noexcept {
    ColumnState s;
    s.columns_ = columns;
    s.capacity_ = s.size_ = n;
    return s;
  }

  // Capacity comes in whole granules of particles, so a workspace that serves runs of
  // varying length up to one granule (a pool's chunks, a growing pool's first steps) reaches
  // its final size on first use instead of reallocating each time a longer run comes.
  static constexpr std::size_t kGranule = 1024;

  // Sets the particle count; allocates only when it exceeds the capacity.
  void resize(std::size_t particles) {
    if (particles > capacity_) {
      const std::size_t granules = (particles + kGranule - 1) / kGranule;
      capacity_ = granules * kGranule;
      stride_ = AlignedBuffer<Scalar>::round_up(capacity_ * sizeof(Scalar)) / sizeof(Scalar);
      storage_.reset(stride_ * kColumns);
      for (std::size_t c = 0; c < kColumns; ++c) columns_[c] = storage_.data() + c * stride_;
    }
    size_ = particles;
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t dimension() const noexcept { return size_ * kColumns; }
  [[nodiscard]] Scalar* column(std::size_t c) noexcept { return columns_[c]; }
  [[nodiscard]] const Scalar* column(std::size_t c) const noexcept { return columns_[c]; }

  // The columns [first, last) that a Part covers.
  static constexpr std::array<std::size_t, 2> columns_of(Part p) {
    switch (p) {
      case Part::position: return {0, 3};
      case Part::velocity: return {3, 6};
      default: return {0, 6};
    }
  }

 private:
  AlignedBuffer<Scalar> storage_;
  std::array<Scalar*, kColumns> columns_{};  // into storage_, or a view's borrowed columns
  std::size_t stride_ = 0;
  std::size_t capacity_ = 0;
  std::size_t size_ = 0;
};

}  // namespace plume
