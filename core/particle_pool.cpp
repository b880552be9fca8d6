#include "core/particle_pool.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

#include "core/parallel.hpp"

namespace plume {
namespace {

// The value a freshly spawned particle holds in each column.
float initial_value(Attribute a) {
  switch (a) {
    case Attribute::inverse_mass:
    case Attribute::red:
    case Attribute::green:
    case Attribute::blue:
    case Attribute::alpha:
    case Attribute::size: return 1.0f;
    case Attribute::lifetime: return std::numeric_limits<float>::infinity();
    default: return 0.0f;
  }
}

}  // namespace

bool holds_column(ColumnGroup groups, Attribute a) noexcept {
  switch (a) {
    case Attribute::age:
    case Attribute::lifetime: return contains(groups, ColumnGroup::life);
    case Attribute::red:
    case Attribute::green:
    case Attribute::blue:
    case Attribute::alpha: return contains(groups, ColumnGroup::colour);
    case Attribute::size: return contains(groups, ColumnGroup::size);
    default: return true;  // position, velocity, inverse mass
  }
}

ParticlePool::ParticlePool(const PoolDescription& description) : capacity_(description.capacity) {
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    if (holds_column(description.groups, static_cast<Attribute>(a))) columns_[a].reset(capacity_);
  }
  serial_.reset(capacity_);
  dying_.reset(capacity_);
}

void ParticlePool::restore_counts(std::size_t alive, std::uint64_t next_serial, std::uint64_t overflowed) noexcept {
  alive_ = std::min(alive, capacity_);
  next_serial_ = next_serial;
  overflowed_ = overflowed;
  std::fill(dying_.data(), dying_.data() + capacity_, std::uint8_t{0});
}

SpawnRange ParticlePool::spawn(std::size_t count) {
  const std::size_t granted = std::min(count, capacity_ - alive_);
  overflowed_ += count - granted;
  const SpawnRange range{alive_, granted};
  for (std::size_t a = 0; a < kAttributeCount; ++a) {
    if (columns_[a].empty()) continue;
    float* column = columns_[a].data() + range.first;
    std::fill(column, column + granted, initial_value(static_cast<Attribute>(a)));
  }
  for (std::size_t i = 0; i < granted; ++i) {
    serial_[range.first + i] = next_serial_++;
    dying_[range.first + i] = 0;
  }
  alive_ += granted;
  return range;
}

void ParticlePool::move_particle(std::size_t from, std::size_t to) noexcept {
  for (auto& column : columns_) {
    if (!column.empty()) column[to] = column[from];
  }
  serial_[to] = serial_[from];
}

// Hole filling from the tail. Walk i upwards; when slot i is marked, shrink the tail past
// every marked particle and move the last live one into slot i. The particle moved in is
// known to be live, so i may advance: the swap-remove bug of skipping a moved-in particle
// that is itself marked cannot happen, because marked tail particles are dropped first.
// Marks are 0 or 1, so memchr finds the next hole, skipping runs of survivors at memory speed.
std::size_t ParticlePool::compact() noexcept {
  std::size_t end = alive_;
  std::size_t i = 0;
  while (i < end) {
    const void* hole = std::memchr(dying_.data() + i, 1, end - i);
    if (hole == nullptr) break;
    i = static_cast<std::size_t>(static_cast<const std::uint8_t*>(hole) - dying_.data());
    do {
      --end;
    } while (end > i && dying_[end] != 0);
    if (end == i) break;  // everything from i on was marked
    move_particle(end, i);
    dying_[i] = 0;
    ++i;
  }
  const std::size_t removed = alive_ - end;
  alive_ = end;
  return removed;
}

// Each column is gathered into the scratch, which then takes the column's place: one pass
// a column, in parallel blocks that each write their own range.
void ParticlePool::permute(std::span<const std::uint32_t> order, AlignedBuffer<float>& scratch,
                           AlignedBuffer<std::uint64_t>& serial_scratch) {
  const auto gather = [&](auto& column, auto& into) {
    parallel_blocks(alive_, kStreamGrain, [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) into[k] = column[order[k]];
    });
    std::swap(column, into);
  };
  for (auto& column : columns_) {
    if (!column.empty()) gather(column, scratch);
  }
  gather(serial_, serial_scratch);
}

std::size_t ParticlePool::bytes() const noexcept {
  std::size_t total = 0;
  for (const auto& column : columns_) {
    total += AlignedBuffer<float>::round_up(column.capacity() * sizeof(float));
  }
  return total + AlignedBuffer<std::uint64_t>::round_up(serial_.capacity() * sizeof(std::uint64_t)) +
         AlignedBuffer<std::uint8_t>::round_up(dying_.capacity());
}

}  // namespace plume
