// cube_store: cubes saved and loaded through both HAL storage backends (the simulator's host
// directory and the ERS-7 memory stick over the shim), every refusal keeping the previous map in
// use, power cuts during a save, no allocation, golden file bytes.
#include "firmware/vision/cube_store.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hal/sim/sim_backend.h"
#include "test_support/alloc_guard.h"
#include "test_support/golden.h"
#if defined(AIBO_CUBE_STORE_HAVE_MS)
#include "hal/ers7/ms_storage.h"
#include "openr_shim/memory_stick.h"
#endif

namespace aibo::vision {
using hal::Status;
using test::Digest;
using test::Golden;
namespace {

// Small formats, so that files fit the shim's memory stick (4096 bytes per file).
using SmallCube = ColourCube<CubeFormat<4, 4, 4, CubePacking::kNibble>>;          // 2048 B
using SmallTwoLevel = ColourCube<CubeFormat<4, 4, 4, CubePacking::kTwoLevel, 64>>;  // 2176 B
using OtherResolution = ColourCube<CubeFormat<3, 4, 4, CubePacking::kNibble>>;    // 1024 B

template <typename Cube>
void fill_map(Cube& c, std::uint32_t salt) {
  ASSERT_EQ(c.fill([salt](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    if (icr * 2 > (1u << Cube::kCrBits) + icb) return Label::kOrange;
    if (((iy * 7 + icb * 3 + icr + salt) % 23u) == 0) return Label::kPink;
    if (salt % 3u == 2 && iy == 1) return Label::kWhite;
    return iy < (1u << Cube::kYBits) / 3 ? Label::kDarkBlue : Label::kGreen;
  }), CubeStatus::kOk);
}

template <typename Cube>
std::uint64_t cube_digest(const Cube& c) {
  Digest d;
  for (std::uint32_t iy = 0; iy < (1u << Cube::kYBits); ++iy)
    for (std::uint32_t icb = 0; icb < (1u << Cube::kCbBits); ++icb)
      for (std::uint32_t icr = 0; icr < (1u << Cube::kCrBits); ++icr)
        d.add_u8(label_index(c.cell(iy, icb, icr)));
  return d.value();
}

// Everything a store needs, on the heap of the test (the firmware itself allocates nothing).
template <typename Cube>
struct Rig {
  explicit Rig(hal::Storage& st, std::uint32_t salt,
               std::size_t buffer_bytes = cube_file_capacity_bytes<Cube>())
      : a(std::make_unique<Cube>()),
        b(std::make_unique<Cube>()),
        buffer(buffer_bytes),
        store(st, *a, *b, buffer.data(), buffer.size()) {
    fill_map(*a, salt);
  }
  std::unique_ptr<Cube> a, b;
  std::vector<std::uint8_t> buffer;
  CubeStore<Cube> store;
};

std::string fresh_dir(const char* tag) {
  const std::string d =
      ::testing::TempDir() + "aibo_cube_store_" + tag + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  return d;
}

std::vector<std::uint8_t> read_file(hal::Storage& st, const char* name) {
  std::vector<std::uint8_t> buf(1u << 18);
  std::size_t n = 0;
  EXPECT_EQ(st.read(name, buf.data(), buf.size(), &n), Status::kOk) << name;
  buf.resize(n);
  return buf;
}

// One file in a fixed array: a storage that never allocates, for the no-allocation checks on the
// default (128 KB) cube, which is larger than the shim's stick allows.
class RamStorage final : public hal::Storage {
 public:
  static constexpr std::size_t kCapacity = 1u << 18;
  Status read(const char* name, std::uint8_t* buffer, std::size_t capacity,
              std::size_t* bytes_read) override {
    if (name == nullptr || bytes_read == nullptr) return Status::kNullArgument;
    if (hal::check_file_name(name) != Status::kOk) return Status::kBadName;
    if (!present_ || std::strcmp(name, name_.data()) != 0) return Status::kNotFound;
    *bytes_read = bytes_;
    if (capacity < bytes_) return Status::kBufferTooSmall;
    std::memcpy(buffer, data_.data(), bytes_);
    return Status::kOk;
  }
  Status write(const char* name, const std::uint8_t* data, std::size_t bytes) override {
    return replace(name, data, bytes);
  }
  Status replace(const char* name, const std::uint8_t* data, std::size_t bytes) override {
    if (name == nullptr || data == nullptr) return Status::kNullArgument;
    if (hal::check_file_name(name) != Status::kOk) return Status::kBadName;
    if (bytes > kCapacity) return Status::kNoSpace;
    std::memcpy(data_.data(), data, bytes);
    std::strncpy(name_.data(), name, name_.size() - 1);
    bytes_ = bytes;
    present_ = true;
    return Status::kOk;
  }

 private:
  std::array<std::uint8_t, kCapacity> data_{};
  std::array<char, hal::kMaxFileNameChars + 1> name_{};
  std::size_t bytes_ = 0;
  bool present_ = false;
};

TEST(CubeStore, BankNamesAndCapacities) {
  char name[kCubeBankNameBytes];
  ASSERT_TRUE(cube_bank_name(0, name));
  EXPECT_STREQ(name, "CUBE0.BIN");
  ASSERT_TRUE(cube_bank_name(kCubeBankSize - 1, name));
  EXPECT_STREQ(name, "CUBE7.BIN");
  EXPECT_EQ(hal::check_file_name(name), Status::kOk);
  EXPECT_FALSE(cube_bank_name(kCubeBankSize, name));
  EXPECT_STREQ(name, "");
  EXPECT_FALSE(cube_bank_name(-1, name));
  EXPECT_EQ(cube_file_capacity_bytes<DefaultCube>(), 131096u);
  EXPECT_EQ(cube_file_capacity_bytes<SmallCube>(), 24u + 2048u);
  // A two-level cube with every detail block in use produces exactly the capacity.
  auto t = std::make_unique<SmallTwoLevel>();
  ASSERT_EQ(t->fill([](std::uint32_t iy, std::uint32_t icb, std::uint32_t icr) {
    return ((iy + icb + icr) & 1u) != 0 ? Label::kPink : Label::kGreen;
  }), CubeStatus::kOk);
  EXPECT_EQ(t->detail_blocks_used(), 64u);
  EXPECT_EQ(cube_serialized_bytes(*t), cube_file_capacity_bytes<SmallTwoLevel>());
}

template <typename Cube>
void round_trip(hal::Storage& st, const char* name) {
  Rig<Cube> writer(st, 1), reader(st, 2);
  const std::uint64_t want = cube_digest(*writer.a);
  ASSERT_NE(want, cube_digest(reader.store.active()));
  const CubeStoreResult w = writer.store.save(name);
  ASSERT_TRUE(w.ok()) << cube_store_reason(w);
  EXPECT_EQ(w.file_bytes, cube_serialized_bytes(*writer.a));
  const Cube* before = &reader.store.active();
  const CubeStoreResult r = reader.store.load(name);
  ASSERT_TRUE(r.ok()) << cube_store_reason(r);
  EXPECT_EQ(r.file_bytes, w.file_bytes);
  EXPECT_EQ(cube_digest(reader.store.active()), want);
  EXPECT_NE(&reader.store.active(), before);  // the staging cube swapped in
  EXPECT_EQ(&reader.store.active(), reader.b.get());
  EXPECT_EQ(reader.store.loads(), 1u);
  // A second load swaps back into the first cube.
  ASSERT_TRUE(reader.store.load(name).ok());
  EXPECT_EQ(&reader.store.active(), reader.a.get());
  EXPECT_EQ(cube_digest(reader.store.active()), want);
}

TEST(CubeStore, RoundTripThroughTheHostDirectory) {
  hal::sim::HostDirStorage st(fresh_dir("rt"));
  round_trip<DefaultCube>(st, "CUBE0.BIN");
  round_trip<SmallCube>(st, "SMALL.BIN");
  round_trip<SmallTwoLevel>(st, "TWO.BIN");
}

TEST(CubeStore, SaveAndLoadDoNotAllocate) {
  auto st = std::make_unique<RamStorage>();
  Rig<DefaultCube> writer(*st, 4), reader(*st, 5);
  CubeStoreResult w{}, r{};
  AIBO_EXPECT_NO_ALLOC(w = writer.store.save("CUBE0.BIN"));
  ASSERT_TRUE(w.ok()) << cube_store_reason(w);
  AIBO_EXPECT_NO_ALLOC(r = reader.store.load("CUBE0.BIN"));
  ASSERT_TRUE(r.ok()) << cube_store_reason(r);
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(writer.store.active()));
  AIBO_EXPECT_NO_ALLOC(r = reader.store.load("NONE.BIN"));
  EXPECT_EQ(r.status, CubeStoreStatus::kNotFound);
}

TEST(CubeStore, BankByIndex) {
  hal::sim::HostDirStorage st(fresh_dir("bank"));
  Rig<SmallCube> a(st, 1), b(st, 7);
  ASSERT_TRUE(a.store.save_bank(3).ok());
  ASSERT_TRUE(b.store.save_bank(7).ok());
  EXPECT_EQ(a.store.save_bank(8).status, CubeStoreStatus::kBadName);
  EXPECT_EQ(a.store.load_bank(-1).status, CubeStoreStatus::kBadName);
  EXPECT_EQ(a.store.load_bank(0).status, CubeStoreStatus::kNotFound);
  Rig<SmallCube> reader(st, 2);
  ASSERT_TRUE(reader.store.load_bank(7).ok());
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(b.store.active()));
  ASSERT_TRUE(reader.store.load_bank(3).ok());
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(a.store.active()));
  EXPECT_EQ(read_file(st, "CUBE3.BIN").size(), cube_serialized_bytes(a.store.active()));
}

// Writes `bytes` under `name` (replacing), then loads it and checks that the load is refused with
// `want`, the previous map still in use: same object, same cells, load counter unchanged.
template <typename Cube>
void expect_refused(hal::Storage& st, Rig<Cube>& rig, const char* name,
                    const std::vector<std::uint8_t>* bytes, CubeStoreStatus want,
                    CubeIoStatus want_format, const char* why, bool storage_allocates) {
  if (bytes != nullptr) {
    ASSERT_EQ(st.replace(name, bytes->data(), bytes->size()), Status::kOk) << why;
  }
  const Cube* active_before = &rig.store.active();
  const std::uint64_t digest_before = cube_digest(rig.store.active());
  const std::uint32_t loads_before = rig.store.loads();
  CubeStoreResult r{};
  if (storage_allocates) {  // the host directory builds paths in std::string
    r = rig.store.load(name);
  } else {
    AIBO_EXPECT_NO_ALLOC(r = rig.store.load(name));
  }
  EXPECT_EQ(r.status, want) << why << ": " << cube_store_reason(r);
  EXPECT_EQ(r.format, want_format) << why;
  EXPECT_EQ(&rig.store.active(), active_before) << why;
  EXPECT_EQ(cube_digest(rig.store.active()), digest_before) << why;
  EXPECT_EQ(rig.store.loads(), loads_before) << why;
  EXPECT_NE(std::string(cube_store_reason(r)), "ok") << why;
}

void patch_checksum(std::vector<std::uint8_t>& f) {
  const std::uint32_t sum =
      cube_io_detail::fnv1a32(cube_io_detail::fnv1a32(cube_io_detail::kFnvBasis, f.data(), 20),
                              f.data() + kCubeHeaderBytes, f.size() - kCubeHeaderBytes);
  for (int i = 0; i < 4; ++i) f[20 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(sum >> (8 * i));
}

// Every failure kind on one backend; `io_error` arms a fault so that the next read fails.
template <typename Arm>
void every_refusal_keeps_the_previous_map(hal::Storage& st, Arm arm_io_error, Arm disarm,
                                          bool storage_allocates) {
  Rig<SmallCube> src(st, 1);
  ASSERT_TRUE(src.store.save("GOOD.BIN").ok());
  const std::vector<std::uint8_t> good = read_file(st, "GOOD.BIN");
  ASSERT_EQ(good.size(), cube_file_capacity_bytes<SmallCube>());

  Rig<SmallCube> rig(st, 2);
  // Make the previous map one that was itself loaded, so both cubes hold maps.
  ASSERT_TRUE(rig.store.load("GOOD.BIN").ok());
  fill_map(rig.store.active_mut(), 9);
  ASSERT_NE(cube_digest(rig.store.active()), cube_digest(src.store.active()));

  expect_refused(st, rig, "NONE.BIN", nullptr, CubeStoreStatus::kNotFound, CubeIoStatus::kOk,
                 "missing", storage_allocates);
  expect_refused(st, rig, "bad name", nullptr, CubeStoreStatus::kBadName, CubeIoStatus::kOk,
                 "bad name", storage_allocates);
  auto big = good;
  big.push_back(0);
  expect_refused(st, rig, "BIG.BIN", &big, CubeStoreStatus::kFileTooLarge, CubeIoStatus::kOk,
                 "one byte longer than any cube of the format", storage_allocates);
  for (std::size_t keep : {std::size_t{0}, std::size_t{10}, kCubeHeaderBytes, good.size() / 2,
                           good.size() - 1}) {
    std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(keep));
    expect_refused(st, rig, "CUT.BIN", &cut, CubeStoreStatus::kBadFile, CubeIoStatus::kTruncated,
                   ("truncated to " + std::to_string(keep)).c_str(), storage_allocates);
  }
  auto corrupt = good;
  corrupt[kCubeHeaderBytes + 700] ^= 0x01;
  expect_refused(st, rig, "BAD.BIN", &corrupt, CubeStoreStatus::kBadFile,
                 CubeIoStatus::kChecksumMismatch, "payload bit flipped", storage_allocates);
  auto bad_sum = good;
  bad_sum[22] ^= 0x80;
  expect_refused(st, rig, "BAD.BIN", &bad_sum, CubeStoreStatus::kBadFile,
                 CubeIoStatus::kChecksumMismatch, "checksum bit flipped", storage_allocates);
  auto magic = good;
  magic[0] = 'X';
  expect_refused(st, rig, "BAD.BIN", &magic, CubeStoreStatus::kBadFile, CubeIoStatus::kBadMagic,
                 "magic", storage_allocates);
  auto version = good;
  version[4] = static_cast<std::uint8_t>(kCubeFileVersion + 1);
  patch_checksum(version);
  expect_refused(st, rig, "BAD.BIN", &version, CubeStoreStatus::kBadFile,
                 CubeIoStatus::kUnsupportedVersion, "newer version", storage_allocates);
  auto labels = good;
  labels[10] = kLabelCount + 1;
  patch_checksum(labels);
  expect_refused(st, rig, "BAD.BIN", &labels, CubeStoreStatus::kBadFile,
                 CubeIoStatus::kLabelSetMismatch, "label count", storage_allocates);
  auto mask = good;
  mask[11] ^= 0x08;  // claims (or drops) a label the cells do not hold; checksum fixed
  patch_checksum(mask);
  expect_refused(st, rig, "BAD.BIN", &mask, CubeStoreStatus::kBadFile,
                 CubeIoStatus::kLabelSetMismatch, "label mask", storage_allocates);
  auto cell = good;
  cell[kCubeHeaderBytes + 5] = 0xff;  // label 15 in both nibbles; checksum fixed
  patch_checksum(cell);
  expect_refused(st, rig, "BAD.BIN", &cell, CubeStoreStatus::kBadFile, CubeIoStatus::kBadContent,
                 "cell out of range", storage_allocates);
  {  // a valid file of another resolution
    auto other = std::make_unique<OtherResolution>();
    fill_map(*other, 3);
    std::vector<std::uint8_t> f(cube_serialized_bytes(*other));
    std::size_t n = 0;
    ASSERT_EQ(save_cube(*other, f.data(), f.size(), &n), CubeIoStatus::kOk);
    expect_refused(st, rig, "OTHER.BIN", &f, CubeStoreStatus::kBadFile,
                   CubeIoStatus::kFormatMismatch, "other resolution", storage_allocates);
  }
  arm_io_error();
  expect_refused(st, rig, "GOOD.BIN", nullptr, CubeStoreStatus::kIoError, CubeIoStatus::kOk,
                 "i/o error", storage_allocates);
  disarm();
  // And the good file still loads afterwards.
  ASSERT_TRUE(rig.store.load("GOOD.BIN").ok());
  EXPECT_EQ(cube_digest(rig.store.active()), cube_digest(src.store.active()));

  // Setup errors and a save into a buffer that is too small.
  Rig<SmallCube> tiny(st, 1, cube_file_capacity_bytes<SmallCube>() - 1);
  CubeStoreResult r = tiny.store.save("TINY.BIN");
  EXPECT_EQ(r.status, CubeStoreStatus::kBufferTooSmall);
  EXPECT_EQ(r.format, CubeIoStatus::kBufferTooSmall);
  expect_refused(st, tiny, "GOOD.BIN", nullptr, CubeStoreStatus::kFileTooLarge, CubeIoStatus::kOk,
                 "buffer too small for the file", storage_allocates);
  auto one = std::make_unique<SmallCube>();
  std::vector<std::uint8_t> buf(cube_file_capacity_bytes<SmallCube>());
  CubeStore<SmallCube> same(st, *one, *one, buf.data(), buf.size());
  EXPECT_EQ(same.load("GOOD.BIN").status, CubeStoreStatus::kBadSetup);
  EXPECT_EQ(same.save("GOOD.BIN").status, CubeStoreStatus::kBadSetup);
  auto two = std::make_unique<SmallCube>();
  CubeStore<SmallCube> nobuf(st, *one, *two, nullptr, 4096);
  EXPECT_EQ(nobuf.load("GOOD.BIN").status, CubeStoreStatus::kBadSetup);
}

TEST(CubeStore, EveryRefusalKeepsThePreviousMapOnTheHostDirectory) {
  hal::sim::HostDirStorage st(fresh_dir("refuse"));
  // The host directory's faults are on writes only; a symlink loop in place of the file makes the
  // read fail (ELOOP) as a failing medium would.
  const std::string path = st.root() + "/GOOD.BIN";
  const std::string aside = st.root() + "/ASIDE";
  every_refusal_keeps_the_previous_map(
      st,
      std::function<void()>([&] {
        std::filesystem::rename(path, aside);
        std::filesystem::create_symlink("GOOD.BIN", path);
      }),
      std::function<void()>([&] {
        std::filesystem::remove(path);
        std::filesystem::rename(aside, path);
      }),
      true);
}

// A power cut after every number of bytes of a save: afterwards the file loads, complete, as the
// old map or the new one.
TEST(CubeStore, APowerCutDuringSaveLeavesTheOldOrTheNewFile) {
  hal::sim::HostDirStorage st(fresh_dir("cut"));
  Rig<SmallCube> old_map(st, 1), new_map(st, 2), reader(st, 3);
  const std::uint64_t old_digest = cube_digest(old_map.store.active());
  const std::uint64_t new_digest = cube_digest(new_map.store.active());
  ASSERT_TRUE(old_map.store.save("CUBE0.BIN").ok());
  const std::size_t bytes = cube_file_capacity_bytes<SmallCube>();
  int saw_old = 0, saw_new = 0;
  for (std::size_t cut = 0; cut <= bytes + 1; cut += (cut < 32 || cut + 32 > bytes) ? 1 : 61) {
    st.cut_power_after(cut);
    const CubeStoreResult w = new_map.store.save("CUBE0.BIN");
    st.cut_power_after(std::uint64_t{1} << 40);  // disarm
    const CubeStoreResult r = reader.store.load("CUBE0.BIN");
    ASSERT_TRUE(r.ok()) << "cut after " << cut << " bytes: " << cube_store_reason(r);
    const std::uint64_t got = cube_digest(reader.store.active());
    if (got == old_digest) {
      ++saw_old;
      EXPECT_EQ(w.status, CubeStoreStatus::kIoError) << cut;
    } else {
      EXPECT_EQ(got, new_digest) << cut;
      EXPECT_TRUE(w.ok()) << cut;
      ++saw_new;
      ASSERT_TRUE(old_map.store.save("CUBE0.BIN").ok());  // back to the old file for the next cut
    }
  }
  EXPECT_GT(saw_old, 40);
  EXPECT_GT(saw_new, 0);
}

TEST(CubeStore, AFullMediumKeepsTheOldFile) {
  hal::sim::HostDirStorage st(fresh_dir("full"));
  Rig<SmallCube> old_map(st, 1), new_map(st, 2), reader(st, 3);
  ASSERT_TRUE(old_map.store.save("CUBE0.BIN").ok());
  // The host directory counts the new file in place of the old one: one byte short of a file.
  st.set_capacity_bytes(cube_file_capacity_bytes<SmallCube>() - 1);
  const CubeStoreResult w = new_map.store.save("CUBE0.BIN");
  EXPECT_EQ(w.status, CubeStoreStatus::kNoSpace) << cube_store_reason(w);
  ASSERT_TRUE(reader.store.load("CUBE0.BIN").ok());
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(old_map.store.active()));
}

TEST(CubeStore, GoldenFileBytes) {
  hal::sim::HostDirStorage st(fresh_dir("golden"));
  Rig<DefaultCube> d(st, 1);
  Rig<SmallCube> s(st, 2);
  Rig<SmallTwoLevel> t(st, 3);
  ASSERT_TRUE(d.store.save("CUBE0.BIN").ok());
  ASSERT_TRUE(s.store.save("CUBE1.BIN").ok());
  ASSERT_TRUE(t.store.save("CUBE2.BIN").ok());
  Golden g("vision_cube_store");
  const char* names[] = {"CUBE0.BIN", "CUBE1.BIN", "CUBE2.BIN"};
  for (const char* n : names) {
    const auto f = read_file(st, n);
    EXPECT_TRUE(g.digest(std::string("file_") + n, Digest().add_bytes(f.data(), f.size())));
    EXPECT_TRUE(g.blocks(std::string("header_") + n, f.data(), kCubeHeaderBytes, 8));
  }
}

#if defined(AIBO_CUBE_STORE_HAVE_MS)
class CubeStoreMs : public ::testing::Test {
 protected:
  void SetUp() override { stick.format(); }
  void TearDown() override {
    stick.restore_power();
    stick.format();
  }
  openr_shim::MemoryStick& stick = openr_shim::memory_stick();
  hal::ers7::MsStorage storage{&hal::ers7::memory_stick_port};
};

TEST_F(CubeStoreMs, RoundTripWithoutAllocation) {
  round_trip<SmallCube>(storage, "CUBE0.BIN");
  round_trip<SmallTwoLevel>(storage, "CUBE1.BIN");
  Rig<SmallCube> writer(storage, 5), reader(storage, 6);
  CubeStoreResult w{}, r{};
  AIBO_EXPECT_NO_ALLOC(w = writer.store.save_bank(2));
  ASSERT_TRUE(w.ok()) << cube_store_reason(w);
  AIBO_EXPECT_NO_ALLOC(r = reader.store.load_bank(2));
  ASSERT_TRUE(r.ok()) << cube_store_reason(r);
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(writer.store.active()));
}

TEST_F(CubeStoreMs, EveryRefusalKeepsThePreviousMap) {
  every_refusal_keeps_the_previous_map(storage, std::function<void()>([&] { stick.cut_power_after(0); }),
                                       std::function<void()>([&] { stick.restore_power(); }),
                                       false);
}

// A power cut after every number of file operations of a save, then a restart.
TEST_F(CubeStoreMs, APowerCutDuringSaveLeavesTheOldOrTheNewFile) {
  Rig<SmallCube> old_map(storage, 1), new_map(storage, 2), reader(storage, 3);
  const std::uint64_t old_digest = cube_digest(old_map.store.active());
  const std::uint64_t new_digest = cube_digest(new_map.store.active());
  int saw_old = 0, saw_new = 0;
  for (int cut = 0; cut < 16; ++cut) {
    stick.format();
    ASSERT_TRUE(old_map.store.save("CUBE0.BIN").ok());
    stick.cut_power_after(cut);
    const CubeStoreResult w = new_map.store.save("CUBE0.BIN");
    stick.restore_power();  // restart
    const CubeStoreResult r = reader.store.load("CUBE0.BIN");
    ASSERT_TRUE(r.ok()) << "cut after " << cut << " ops: " << cube_store_reason(r);
    const std::uint64_t got = cube_digest(reader.store.active());
    if (got == old_digest) {
      ++saw_old;
      EXPECT_FALSE(w.ok()) << cut;
    } else {
      EXPECT_EQ(got, new_digest) << cut;
      ++saw_new;
    }
    EXPECT_EQ(stick.files(), 1) << cut;
  }
  EXPECT_GT(saw_old, 0);
  EXPECT_GT(saw_new, 0);
}

TEST_F(CubeStoreMs, AFullStickKeepsTheOldFile) {
  Rig<SmallCube> old_map(storage, 1), new_map(storage, 2), reader(storage, 3);
  ASSERT_TRUE(old_map.store.save("CUBE0.BIN").ok());
  stick.set_capacity_bytes(cube_file_capacity_bytes<SmallCube>() + 100);  // no room for two copies
  const CubeStoreResult w = new_map.store.save("CUBE0.BIN");
  EXPECT_EQ(w.status, CubeStoreStatus::kNoSpace) << cube_store_reason(w);
  ASSERT_TRUE(reader.store.load("CUBE0.BIN").ok());
  EXPECT_EQ(cube_digest(reader.store.active()), cube_digest(old_map.store.active()));
}

TEST_F(CubeStoreMs, SameBytesAsTheHostDirectory) {
  hal::sim::HostDirStorage host(fresh_dir("same"));
  Rig<SmallCube> m(storage, 2), h(host, 2);
  ASSERT_TRUE(m.store.save("CUBE1.BIN").ok());
  ASSERT_TRUE(h.store.save("CUBE1.BIN").ok());
  EXPECT_EQ(read_file(storage, "CUBE1.BIN"), read_file(host, "CUBE1.BIN"));
}
#endif

}  // namespace
}  // namespace aibo::vision
