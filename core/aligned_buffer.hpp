#pragma once
// A fixed-capacity, 64-byte-aligned array: one cache line per 16 floats, so column loops
// start on a line boundary and vectorise without peeling. Allocated once, never grown in
// place: resizing is a separate, explicit reallocation done outside the step.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>

namespace plume {

inline constexpr std::size_t kCacheLine = 64;

template <class T>
class AlignedBuffer {
  static_assert(std::is_trivially_copyable_v<T>, "columns hold plain numbers");

 public:
  AlignedBuffer() = default;
  explicit AlignedBuffer(std::size_t capacity) { reset(capacity); }

  // Replaces the contents with `capacity` zero-initialised elements.
  void reset(std::size_t capacity) {
    data_.reset();
    capacity_ = 0;
    if (capacity == 0) return;
    const std::size_t bytes = round_up(capacity * sizeof(T));
    void* raw = std::aligned_alloc(kCacheLine, bytes);
    if (raw == nullptr) throw std::bad_alloc();
    std::memset(raw, 0, bytes);
    data_.reset(static_cast<T*>(raw));
    capacity_ = capacity;
  }

  [[nodiscard]] T* data() noexcept { return data_.get(); }
  [[nodiscard]] const T* data() const noexcept { return data_.get(); }
  [[nodiscard]] std::size_t capacity() const noexcept { return capacity_; }
  [[nodiscard]] bool empty() const noexcept { return capacity_ == 0; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }

  // Bytes a column of `capacity` elements occupies, padding included.
  static constexpr std::size_t round_up(std::size_t bytes) {
    return (bytes + kCacheLine - 1) / kCacheLine * kCacheLine;
  }

 private:
  struct Free {
    void operator()(T* p) const noexcept { std::free(p); }
  };
  std::unique_ptr<T[], Free> data_;
  std::size_t capacity_ = 0;
};

}  // namespace plume
