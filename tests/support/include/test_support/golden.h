// Golden files: committed expected values that every target's test binaries check bit-exactly.
//
// A golden file tests/golden/<name>.golden holds one entry per line, `key: kind payload`:
//   digest <16 hex digits>         a Digest over a whole output
//   values <n> <v0> <v1> ...       small integer outputs, kept in full (mismatches list indices)
//   blocks <block> <n> <d0> ...    one digest per block of a large byte output (mismatches list
//                                  the blocks that differ, so a diff points at rows, not a file)
// Setting AIBO_UPDATE_GOLDENS=1 records instead of comparing and rewrites the file when the
// Golden object is destroyed (tools/update-goldens does this on the host build).
#ifndef AIBO_TEST_SUPPORT_GOLDEN_H
#define AIBO_TEST_SUPPORT_GOLDEN_H

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "test_support/digest.h"

namespace aibo::test {

// Folder of the committed golden files (the source tree's tests/golden).
std::string golden_dir();
// Folder of ../shared/data/real, or "" when it is absent (tests then skip).
std::string shared_real_data_dir();
bool updating_goldens();

class Golden {
 public:
  explicit Golden(std::string name);
  ~Golden();
  Golden(const Golden&) = delete;
  Golden& operator=(const Golden&) = delete;

  ::testing::AssertionResult digest(const std::string& key, const Digest& d);
  ::testing::AssertionResult values(const std::string& key, const std::vector<std::int64_t>& v);
  ::testing::AssertionResult blocks(const std::string& key, const void* data, std::size_t bytes,
                                    std::size_t block_bytes);

  template <typename Int>
  ::testing::AssertionResult int_values(const std::string& key, const Int* v, std::size_t n) {
    std::vector<std::int64_t> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = static_cast<std::int64_t>(v[i]);
    return values(key, w);
  }

 private:
  ::testing::AssertionResult check(const std::string& key, const std::string& kind,
                                   const std::vector<std::string>& payload);
  std::string path_;
  std::map<std::string, std::string> entries_;
  bool dirty_ = false;
};

}  // namespace aibo::test

#endif
