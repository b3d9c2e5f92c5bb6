// Canonical, byte-order independent digests of firmware outputs (host-side test support).
//
// Every value is serialised little-endian at its declared width before it enters a 64-bit FNV-1a
// hash, so the same values give the same digest on the host, the ERS-7 (little-endian MIPS) and
// the big-endian MIPS build. Digests are what the golden files under tests/golden/ hold.
#ifndef AIBO_TEST_SUPPORT_DIGEST_H
#define AIBO_TEST_SUPPORT_DIGEST_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace aibo::test {

class Digest {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ull;
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;

  Digest& add_u8(std::uint8_t v) {
    state_ = (state_ ^ v) * kPrime;
    return *this;
  }
  Digest& add_u16(std::uint16_t v) { return add_le(v, 2); }
  Digest& add_u32(std::uint32_t v) { return add_le(v, 4); }
  Digest& add_u64(std::uint64_t v) { return add_le(v, 8); }
  Digest& add_i8(std::int8_t v) { return add_u8(static_cast<std::uint8_t>(v)); }
  Digest& add_i16(std::int16_t v) { return add_u16(static_cast<std::uint16_t>(v)); }
  Digest& add_i32(std::int32_t v) { return add_u32(static_cast<std::uint32_t>(v)); }
  Digest& add_i64(std::int64_t v) { return add_u64(static_cast<std::uint64_t>(v)); }
  Digest& add_bool(bool v) { return add_u8(v ? 1 : 0); }
  // Bytes as they are (already a byte sequence, so no order question arises).
  Digest& add_bytes(const void* data, std::size_t n);
  // Length-prefixed, so that ("ab","c") and ("a","bc") differ.
  Digest& add_string(const std::string& s);

  template <typename Int>
  Digest& add_array(const Int* values, std::size_t n) {
    add_u64(n);
    for (std::size_t i = 0; i < n; ++i) add_int(values[i]);
    return *this;
  }

  template <typename Int>
  Digest& add_int(Int v) {
    static_assert(sizeof(Int) <= 8, "integers up to 64 bits");
    if constexpr (sizeof(Int) == 1) {
      return add_u8(static_cast<std::uint8_t>(v));
    } else {
      return add_le(static_cast<std::uint64_t>(v), sizeof(Int));
    }
  }

  std::uint64_t value() const { return state_; }
  std::string hex() const;

 private:
  Digest& add_le(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) add_u8(static_cast<std::uint8_t>(v >> (8 * i)));
    return *this;
  }
  std::uint64_t state_ = kOffsetBasis;
};

// 16 lower-case hex digits, most significant first.
std::string hex64(std::uint64_t v);

}  // namespace aibo::test

#endif
