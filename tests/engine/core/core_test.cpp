#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <vector>

#include "lgp/core/error.hpp"
#include "lgp/core/file.hpp"
#include "lgp/core/memory.hpp"
#include "lgp/core/pose.hpp"
#include "lgp/core/rng.hpp"
#include "lgp/core/stats.hpp"
#include "lgp/core/thread.hpp"

namespace lgp {
namespace {

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(1), b(1), c(2);
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, FixedStreamForSeedZero) {
  // The stream is part of the file-format promise (`lgp gen`: same seed, same bytes): pin it.
  Rng r(0);
  EXPECT_EQ(r.next(), 0x99ec5f36cb75f2b4ULL);
}

TEST(Rng, DistributionsHaveTheirMoments) {
  Rng r(9);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  std::vector<int> counts(5, 0);
  for (int i = 0; i < n; ++i) {
    const double u = r.normal(1.0, 2.0);
    sum += u;
    sum2 += u * u;
    const int k = r.integer(5);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 5);
    counts[k]++;
    const double v = r.uniform(-3, -1);
    ASSERT_GE(v, -3);
    ASSERT_LT(v, -1);
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(var, 4.0, 0.06);
  for (int c : counts) EXPECT_NEAR(c, n / 5, n / 100);
}

TEST(Pose, ComposeInverseAndApply) {
  const Pose a(Vec3(1, 2, 3), Quat(Eigen::AngleAxisd(0.5, Vec3(1, 0, 1).normalized())));
  const Pose b = Pose::fromXYZYaw(Vec3(-1, 0, 0.5), 1.2);
  EXPECT_TRUE((a * a.inverse()).isApprox(Pose()));
  const Vec3 x(0.3, -0.7, 0.2);
  EXPECT_TRUE(((a * b) * x).isApprox(a * (b * x)));
}

TEST(InputError, MessageNamesFileLineColumnAndField) {
  const InputError e("scene.yaml", 12, 5, "objects[3].size", "must be positive, got -0.1");
  EXPECT_STREQ(e.what(), "scene.yaml:12:5: 'objects[3].size': must be positive, got -0.1");
  EXPECT_EQ(e.line(), 12);
  const InputError flag("--objects", "must be in 1..1000, got 0");
  EXPECT_STREQ(flag.what(), "'--objects': must be in 1..1000, got 0");
}

TEST(File, AtomicWriteLeavesNoTemporaryAndFailsCleanly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lgp_core_test_files";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.txt").string();
  writeFileAtomic(path, "hello\n");
  EXPECT_EQ(readFile(path), "hello\n");
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 1);
  EXPECT_THROW(writeFileAtomic((dir / "missing" / "x.txt").string(), "x"), InputError);
  EXPECT_THROW(readFile((dir / "nope").string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lgp

namespace lgp {
namespace {

// The one median the benchmarks and the search's counters share: odd and even counts, unsorted
// input with repeats, and the empty sample.
TEST(Median, OddEvenUnsortedAndEmpty) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({4.0}), 4.0);
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median({8.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_EQ(median({2.0, 2.0, 9.0, 2.0, 7.0, 1.0}), 2.0);
  EXPECT_EQ(median({10.0, 40.0, 20.0, 30.0, 50.0, 60.0}), 35.0);
}

}  // namespace
// The allocator settings are within glibc's limits (mallopt refuses an M_MMAP_THRESHOLD above
// 32 MiB on 64-bit systems, silently to a caller that ignores its result). Under AddressSanitizer
// or ThreadSanitizer malloc is the sanitizer's, whose mallopt applies nothing and says so.
TEST(Memory, KeepFreedMemoryIsAccepted) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_FALSE(keepFreedMemory());
#elif defined(__GLIBC__)
  EXPECT_TRUE(keepFreedMemory());
#else
  EXPECT_FALSE(keepFreedMemory());
#endif
  std::vector<double> big(4 << 20, 1.0);  // 32 MiB: still works either way
  EXPECT_EQ(big.back(), 1.0);
}

}  // namespace lgp

// Thread niceness (core/thread.hpp): lowered per thread, never raised, other threads untouched.
TEST(ThreadNice, LowersOnlyTheCallingThread) {
  const int before = lgp::threadNice();
  int inside = -1, afterRaise = -1;
  std::thread t([&] {
    EXPECT_TRUE(lgp::setThreadNice(before + 3 > 19 ? 19 : before + 3));
    inside = lgp::threadNice();
    EXPECT_TRUE(lgp::setThreadNice(0));  // a raise is left alone, not an error
    afterRaise = lgp::threadNice();
  });
  t.join();
  EXPECT_EQ(inside, std::min(before + 3, 19));
  EXPECT_EQ(afterRaise, inside);
  EXPECT_EQ(lgp::threadNice(), before);
}
