#include "hal/ers7/ms_storage.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "openr_shim/memory_stick.h"
#include "test_support/alloc_guard.h"

namespace aibo::hal::ers7 {
namespace {

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

class MsStorageTest : public ::testing::Test {
 protected:
  void SetUp() override { openr_shim::memory_stick().format(); }
  std::string read_all(const char* name, Status* s) {
    std::vector<std::uint8_t> buf(512);
    std::size_t n = 0;
    *s = storage.read(name, buf.data(), buf.size(), &n);
    return std::string(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
  }
  openr_shim::MemoryStick& stick = openr_shim::memory_stick();
  MsStorage storage{&memory_stick_port};
};

TEST_F(MsStorageTest, TwinNamesStayLegalFatNames) {
  char out[kMsNameBytes];
  ASSERT_TRUE(make_twin_name("CUBE.DAT", 'N', out));
  EXPECT_STREQ(out, "CUBE~N.DAT");
  ASSERT_TRUE(make_twin_name("ABCDEF.123", 'O', out));
  EXPECT_STREQ(out, "ABCDEF~O.123");  // 8.3 exactly
  ASSERT_TRUE(make_twin_name("X", 'O', out));
  EXPECT_STREQ(out, "X~O");
  EXPECT_FALSE(make_twin_name("bad", 'N', out));
}

TEST_F(MsStorageTest, ReadWriteReplace) {
  const auto a = bytes_of("first");
  const auto b = bytes_of("second, longer");
  Status s;
  Status w = Status::kCount;
  AIBO_EXPECT_NO_ALLOC(w = storage.write("CUBE.DAT", a.data(), a.size()));
  EXPECT_EQ(w, Status::kOk);
  EXPECT_EQ(read_all("CUBE.DAT", &s), "first");
  EXPECT_EQ(storage.write("CUBE.DAT", b.data(), b.size()), Status::kExists);
  AIBO_EXPECT_NO_ALLOC(w = storage.replace("CUBE.DAT", b.data(), b.size()));
  EXPECT_EQ(w, Status::kOk);
  EXPECT_EQ(read_all("CUBE.DAT", &s), "second, longer");
  EXPECT_EQ(stick.files(), 1);  // no twins left behind
}

TEST_F(MsStorageTest, ErrorsHaveStatuses) {
  const auto a = bytes_of("0123456789");
  std::uint8_t buf[4] = {7, 7, 7, 7};
  std::size_t n = 99;
  EXPECT_EQ(storage.read("NONE", buf, sizeof(buf), &n), Status::kNotFound);
  ASSERT_EQ(storage.write("TEN", a.data(), a.size()), Status::kOk);
  EXPECT_EQ(storage.read("TEN", buf, sizeof(buf), &n), Status::kBufferTooSmall);
  EXPECT_EQ(n, 10u);
  EXPECT_EQ(buf[0], 7);
  EXPECT_EQ(storage.read("TEN~N", buf, sizeof(buf), &n), Status::kBadName);
  EXPECT_EQ(storage.write("lower", a.data(), a.size()), Status::kBadName);
  EXPECT_EQ(storage.replace("/MS/X", a.data(), a.size()), Status::kBadName);
  EXPECT_EQ(storage.read("TEN", buf, sizeof(buf), nullptr), Status::kNullArgument);
  stick.set_capacity_bytes(25);
  const auto big = bytes_of("0123456789abcdef");
  EXPECT_EQ(storage.replace("TEN", big.data(), big.size()), Status::kNoSpace);  // 10 + 16 > 25
  Status s;
  EXPECT_EQ(read_all("TEN", &s), "0123456789");
  EXPECT_EQ(stick.files(), 1);
}

// A power cut after every possible number of file operations, then a restart: the file is always
// there, whole, with the old or the new contents.
TEST_F(MsStorageTest, ReplaceSurvivesAPowerCutAtEveryStep) {
  const auto old_bytes = bytes_of("old contents");
  const auto new_bytes = bytes_of("new contents, different length");
  int saw_old = 0, saw_new = 0;
  for (int cut = 0; cut < 16; ++cut) {
    stick.format();
    ASSERT_EQ(storage.write("MAP.BIN", old_bytes.data(), old_bytes.size()), Status::kOk);
    stick.cut_power_after(cut);
    const Status r = storage.replace("MAP.BIN", new_bytes.data(), new_bytes.size());
    stick.restore_power();  // restart
    Status s;
    const std::string got = read_all("MAP.BIN", &s);
    ASSERT_EQ(s, Status::kOk) << "cut after " << cut << " ops";
    if (got == "old contents") {
      ++saw_old;
      EXPECT_NE(r, Status::kOk) << cut;
    } else {
      EXPECT_EQ(got, "new contents, different length") << cut;
      ++saw_new;
    }
    EXPECT_EQ(stick.files(), 1) << "recovery leaves only the file, cut " << cut;
  }
  EXPECT_GT(saw_old, 2);  // the cut really hit the protocol's steps
  EXPECT_GT(saw_new, 2);
}

TEST_F(MsStorageTest, AnInterruptedCreateLeavesNothing) {
  const auto a = bytes_of("abcdef");
  for (int cut = 0; cut < 4; ++cut) {
    stick.format();
    stick.cut_power_after(cut);
    const Status w = storage.write("LOG.DAT", a.data(), a.size());
    stick.restore_power();
    Status s;
    const std::string got = read_all("LOG.DAT", &s);
    if (w == Status::kOk) {
      EXPECT_EQ(got, "abcdef");
    } else {
      EXPECT_TRUE(s == Status::kNotFound || got == "abcdef") << cut;
    }
  }
}

}  // namespace
}  // namespace aibo::hal::ers7
