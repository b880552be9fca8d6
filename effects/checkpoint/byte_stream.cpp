#include "effects/checkpoint/byte_stream.hpp"

#include <bit>

#include "effects/checkpoint/checkpoint_error.hpp"

namespace plume {
namespace {

template <class T>
void put(std::vector<std::uint8_t>& bytes, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

template <class T>
T get(std::span<const std::uint8_t> b) {
  T v = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) v |= static_cast<T>(static_cast<T>(b[i]) << (8 * i));
  return v;
}

}  // namespace

void ByteWriter::u32(std::uint32_t v) { put(bytes_, v); }
void ByteWriter::u64(std::uint64_t v) { put(bytes_, v); }
void ByteWriter::f32(float v) { put(bytes_, std::bit_cast<std::uint32_t>(v)); }
void ByteWriter::f64(double v) { put(bytes_, std::bit_cast<std::uint64_t>(v)); }

void ByteWriter::text(std::string_view s) {
  u64(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void ByteWriter::floats(std::span<const float> values) {
  bytes_.reserve(bytes_.size() + 4 * values.size());
  for (const float v : values) f32(v);
}

void ByteWriter::u64s(std::span<const std::uint64_t> values) {
  bytes_.reserve(bytes_.size() + 8 * values.size());
  for (const std::uint64_t v : values) u64(v);
}

void ByteWriter::doubles(std::span<const double> values) {
  bytes_.reserve(bytes_.size() + 8 * values.size());
  for (const double v : values) f64(v);
}

std::span<const std::uint8_t> ByteReader::take(std::size_t n) {
  if (n > left()) throw CheckpointError("the state ends early (truncated or damaged)");
  const auto part = bytes_.subspan(at_, n);
  at_ += n;
  return part;
}

std::uint8_t ByteReader::u8() { return take(1)[0]; }
std::uint32_t ByteReader::u32() { return get<std::uint32_t>(take(4)); }
std::uint64_t ByteReader::u64() { return get<std::uint64_t>(take(8)); }
float ByteReader::f32() { return std::bit_cast<float>(u32()); }
double ByteReader::f64() { return std::bit_cast<double>(u64()); }

std::string ByteReader::text() {
  const auto part = take(count(1));
  return {part.begin(), part.end()};
}

void ByteReader::floats(std::span<float> out) {
  for (float& v : out) v = f32();
}

void ByteReader::u64s(std::span<std::uint64_t> out) {
  for (std::uint64_t& v : out) v = u64();
}

void ByteReader::doubles(std::span<double> out) {
  for (double& v : out) v = f64();
}

std::size_t ByteReader::count(std::size_t item_bytes) {
  const std::uint64_t n = u64();
  if (n > left() / item_bytes) throw CheckpointError("the state ends early (truncated or damaged)");
  return static_cast<std::size_t>(n);
}

}  // namespace plume
