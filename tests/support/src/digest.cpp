#include "test_support/digest.h"

namespace aibo::test {

Digest& Digest::add_bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  for (std::size_t i = 0; i < n; ++i) add_u8(p[i]);
  return *this;
}

Digest& Digest::add_string(const std::string& s) {
  add_u64(s.size());
  return add_bytes(s.data(), s.size());
}

std::string hex64(std::uint64_t v) {
  static const char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = kDigits[v & 0xf];
    v >>= 4;
  }
  return s;
}

std::string Digest::hex() const { return hex64(state_); }

}  // namespace aibo::test
