#include "test_support/golden.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#ifndef AIBO_SOURCE_DIR
#error "AIBO_SOURCE_DIR must name the source tree"
#endif

namespace aibo::test {
namespace {

constexpr std::size_t kMaxListed = 20;  // mismatches printed before "... and N more"

std::vector<std::string> split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s += v[i];
  }
  return s;
}

std::string hex_signed(std::int64_t v) {
  std::ostringstream o;
  if (v < 0) {
    o << "-0x" << std::hex << (0 - static_cast<std::uint64_t>(v));
  } else {
    o << "0x" << std::hex << v;
  }
  return o.str();
}

bool is_dir(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

std::string golden_dir() { return std::string(AIBO_SOURCE_DIR) + "/tests/golden"; }

std::string shared_real_data_dir() {
  if (const char* env = std::getenv("AIBO_SHARED_DIR")) {
    std::string p = std::string(env) + "/data/real";
    return is_dir(p) ? p : std::string();
  }
  std::string p = std::string(AIBO_SOURCE_DIR) + "/../shared/data/real";
  return is_dir(p) ? p : std::string();
}

bool updating_goldens() {
  const char* v = std::getenv("AIBO_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

Golden::Golden(std::string name) : path_(golden_dir() + "/" + name + ".golden") {
  std::ifstream in(path_);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    entries_[line.substr(0, colon)] = line.substr(colon + 2);
  }
}

Golden::~Golden() {
  if (!dirty_) return;
  std::ofstream out(path_, std::ios::trunc);
  out << "# Golden values, checked bit-exactly on every target. Regenerate on purpose with\n"
         "# tools/update-goldens and say why in the commit message.\n";
  for (const auto& [k, v] : entries_) out << k << ": " << v << "\n";
}

::testing::AssertionResult Golden::check(const std::string& key, const std::string& kind,
                                         const std::vector<std::string>& payload) {
  const std::string fresh = kind + " " + join(payload);
  if (updating_goldens()) {
    if (entries_[key] != fresh) {
      entries_[key] = fresh;
      dirty_ = true;
    }
    return ::testing::AssertionSuccess();
  }
  const auto it = entries_.find(key);
  if (it == entries_.end()) {
    return ::testing::AssertionFailure()
           << "no golden value for '" << key << "' in " << path_
           << " (run tools/update-goldens to record it)";
  }
  if (it->second == fresh) return ::testing::AssertionSuccess();

  const std::vector<std::string> want = split(it->second);
  auto fail = ::testing::AssertionFailure();
  fail << "golden mismatch for '" << key << "' in " << path_ << "\n";
  if (want.empty() || want[0] != kind) {
    return fail << "  expected kind '" << (want.empty() ? "" : want[0]) << "', got '" << kind
                << "'";
  }
  if (kind == "digest") {
    return fail << "  expected digest " << (want.size() > 1 ? want[1] : "?") << ", got "
                << payload[0];
  }
  // values and blocks: element-wise, after the header fields.
  const std::size_t header = (kind == "values") ? 1 : 2;
  if (want.size() != payload.size() + 1 || (header == 2 && want[1] != payload[0])) {
    return fail << "  shape differs: expected '" << it->second << "' got '" << fresh << "'";
  }
  std::size_t listed = 0;
  std::size_t differing = 0;
  for (std::size_t i = header; i < payload.size(); ++i) {
    if (want[i + 1] == payload[i]) continue;
    ++differing;
    if (listed++ >= kMaxListed) continue;
    const std::size_t index = i - header;
    if (kind == "values") {
      const std::int64_t e = std::stoll(want[i + 1]);
      const std::int64_t g = std::stoll(payload[i]);
      fail << "  [" << index << "] expected " << hex_signed(e) << " (" << e << "), got "
           << hex_signed(g) << " (" << g << ")\n";
    } else {
      fail << "  block " << index << " (bytes " << index * std::stoull(payload[0]) << "..): "
           << "expected " << want[i + 1] << ", got " << payload[i] << "\n";
    }
  }
  if (listed > kMaxListed) fail << "  ... and " << (listed - kMaxListed) << " more\n";
  return fail << "  " << differing << " of " << (payload.size() - header) << " differ";
}

::testing::AssertionResult Golden::digest(const std::string& key, const Digest& d) {
  return check(key, "digest", {d.hex()});
}

::testing::AssertionResult Golden::values(const std::string& key,
                                          const std::vector<std::int64_t>& v) {
  std::vector<std::string> p;
  p.reserve(v.size() + 1);
  p.push_back(std::to_string(v.size()));
  for (const auto x : v) p.push_back(std::to_string(x));
  return check(key, "values", p);
}

::testing::AssertionResult Golden::blocks(const std::string& key, const void* data,
                                          std::size_t bytes, std::size_t block_bytes) {
  if (block_bytes == 0) return ::testing::AssertionFailure() << "block size 0";
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::vector<std::string> payload;
  payload.push_back(std::to_string(block_bytes));
  const std::size_t n = (bytes + block_bytes - 1) / block_bytes;
  payload.push_back(std::to_string(n));
  for (std::size_t b = 0; b < n; ++b) {
    const std::size_t len = std::min(block_bytes, bytes - b * block_bytes);
    Digest d;
    d.add_bytes(p + b * block_bytes, len);
    payload.push_back(d.hex());
  }
  return check(key, "blocks", payload);
}

}  // namespace aibo::test
