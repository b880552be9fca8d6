#pragma once
// ParticlePool: structure-of-arrays storage for one effect's particles.
//
// Every attribute is its own 64-byte-aligned float column of fixed capacity, so a phase
// touches only the columns it needs and streams them with unit stride. Live particles are
// packed in [0, alive()): spawning appends, killing marks, and compact() fills the holes
// from the tail in one deterministic serial pass (see particle_pool.cpp).
//
// An effect pays for the columns it asks for: the dynamic core (position, velocity,
// inverse mass, serial) is always there; age/lifetime, colour and size are allocated only
// when the description names them. Force accumulators are not stored per particle: the
// solver keeps them in scratch (per cache-sized chunk, or pool-wide for spring systems),
// so they never travel to memory and back.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/aligned_buffer.hpp"

namespace plume {

enum class Attribute : std::uint8_t {
  px, py, pz,        // position
  vx, vy, vz,        // velocity
  inverse_mass,      // 0 pins a particle in place
  age, lifetime,     // seconds lived, seconds to live
  red, green, blue, alpha,
  size,              // world-space diameter
  count
};
inline constexpr std::size_t kAttributeCount = static_cast<std::size_t>(Attribute::count);
// The state of a point mass: position and velocity, in that order.
inline constexpr std::array<Attribute, 6> kStateAttributes = {Attribute::px, Attribute::py, Attribute::pz,
                                                              Attribute::vx, Attribute::vy, Attribute::vz};

// Groups of columns an effect can ask for.
enum class ColumnGroup : std::uint32_t {
  life = 1u << 0,    // age, lifetime
  colour = 1u << 1,  // red, green, blue, alpha
  size = 1u << 2,
};
constexpr ColumnGroup operator|(ColumnGroup a, ColumnGroup b) {
  return static_cast<ColumnGroup>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
constexpr bool contains(ColumnGroup set, ColumnGroup g) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(g)) != 0;
}

// Whether a pool with the optional column groups `groups` has attribute a's column.
[[nodiscard]] bool holds_column(ColumnGroup groups, Attribute a) noexcept;

struct PoolDescription {
  std::size_t capacity = 0;
  ColumnGroup groups{};  // optional column groups beyond the dynamic core
};

// The index range a spawn handed out: [first, first + count).
struct SpawnRange {
  std::size_t first = 0;
  std::size_t count = 0;
};

class ParticlePool {
 public:
  explicit ParticlePool(const PoolDescription& description);
  ParticlePool(const ParticlePool&) = delete;
  ParticlePool& operator=(const ParticlePool&) = delete;
  ParticlePool(ParticlePool&&) noexcept = default;
  ParticlePool& operator=(ParticlePool&&) noexcept = default;

  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] std::size_t alive() const noexcept { return alive_; }
  [[nodiscard]] bool has(Attribute a) const noexcept { return !columns_[index(a)].empty(); }

  // Column pointers; valid for [0, capacity()), meaningful for [0, alive()).
  // Asking for a column the pool was not built with is a programming error (null).
  [[nodiscard]] float* column(Attribute a) noexcept { return columns_[index(a)].data(); }
  [[nodiscard]] const float* column(Attribute a) const noexcept { return columns_[index(a)].data(); }
  [[nodiscard]] std::span<const float> live(Attribute a) const noexcept {
    return {column(a), alive_};
  }
  [[nodiscard]] const std::uint64_t* serial() const noexcept { return serial_.data(); }

  // Appends up to `count` particles, as many as capacity allows; the shortfall is counted
  // in overflowed(). New particles are at rest at the origin with unit mass, age 0, an
  // infinite lifetime, white, size 1, and take the next serial numbers.
  SpawnRange spawn(std::size_t count);

  // Removes every particle at once, keeping the columns (and the serial count) for reuse.
  void clear() noexcept { alive_ = 0; }
  // Marks particle i (< alive()) for removal at the next compact().
  void kill(std::size_t i) noexcept { dying_[i] = 1; }
  [[nodiscard]] bool is_dying(std::size_t i) const noexcept { return dying_[i] != 0; }
  // The kill marks, one byte per particle (1: dying, 0: not), for kernels that mark a run
  // of particles branch-free. Each writes only its own run's bytes, so marking races nothing.
  [[nodiscard]] std::uint8_t* marks() noexcept { return dying_.data(); }

  // Removes every marked particle, keeping each survivor exactly once. Survivors keep their
  // serial; the final order depends only on which particles were marked, never on threads.
  // Returns how many were removed.
  std::size_t compact() noexcept;

  // Reorders the live particles: the particle at order[k] moves to index k, in every column
  // and its serial with it. `order` is a permutation of [0, alive()); no particle may be
  // marked. The scratch buffers (capacity() long) are swapped in for the columns, so nothing
  // allocates; they come back holding stale values. For locality: a neighbour grid's order
  // puts particles that meet next to each other (systems/interaction_step.hpp).
  void permute(std::span<const std::uint32_t> order, AlignedBuffer<float>& scratch,
               AlignedBuffer<std::uint64_t>& serial_scratch);

  [[nodiscard]] std::uint64_t next_serial() const noexcept { return next_serial_; }
  // For a checkpoint being restored: the serial column to fill, and the counts it held.
  // restore_counts() takes alive <= capacity() (clamped) and clears the kill marks.
  [[nodiscard]] std::uint64_t* serial() noexcept { return serial_.data(); }
  void restore_counts(std::size_t alive, std::uint64_t next_serial, std::uint64_t overflowed) noexcept;
  [[nodiscard]] std::uint64_t overflowed() const noexcept { return overflowed_; }
  // Bytes held by the columns: what this pool costs in memory.
  [[nodiscard]] std::size_t bytes() const noexcept;

 private:
  static constexpr std::size_t index(Attribute a) { return static_cast<std::size_t>(a); }
  void move_particle(std::size_t from, std::size_t to) noexcept;

  std::size_t capacity_ = 0;
  std::size_t alive_ = 0;
  std::uint64_t next_serial_ = 0;
  std::uint64_t overflowed_ = 0;
  AlignedBuffer<float> columns_[kAttributeCount];
  AlignedBuffer<std::uint64_t> serial_;
  AlignedBuffer<std::uint8_t> dying_;
};

}  // namespace plume
