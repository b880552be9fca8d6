#pragma once
// Little-endian binary fields, whatever the machine: ByteWriter appends them to a buffer,
// ByteReader takes them back in the same order and throws CheckpointError ("ends early")
// rather than read past the end. Floats travel as their bit patterns, so every value,
// NaN payloads included, comes back to the bit.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace plume {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void f32(float v);
  void f64(double v);
  void text(std::string_view s);  // length (u64), then the bytes
  void floats(std::span<const float> values);
  void u64s(std::span<const std::uint64_t> values);
  void doubles(std::span<const double> values);

  [[nodiscard]] const std::vector<std::uint8_t>& bytes() const noexcept { return bytes_; }
  [[nodiscard]] std::vector<std::uint8_t> take() noexcept { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  std::uint8_t u8();
  std::uint32_t u32();
  std::uint64_t u64();
  float f32();
  double f64();
  std::string text();
  void floats(std::span<float> out);
  void u64s(std::span<std::uint64_t> out);
  void doubles(std::span<double> out);
  // A count (u64) of items of `item_bytes` (>= 1) each that are still to come: one that cannot fit in
  // what is left is refused before anything is sized by it.
  std::size_t count(std::size_t item_bytes);

  [[nodiscard]] std::size_t left() const noexcept { return bytes_.size() - at_; }

 private:
  std::span<const std::uint8_t> take(std::size_t n);

  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace plume
