// The one writer of output files (writeFileAtomic), its registry of temporary files for the
// signal handlers (TempFileGuard, removeRegisteredTempFiles), and the range policy of physical
// numbers (core/magnitudes.hpp).
#include "lgp/core/file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "lgp/core/error.hpp"
#include "lgp/core/magnitudes.hpp"

namespace lgp {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  TempDir() {
    path = fs::temp_directory_path() / ("lgp_file_test." + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

std::string contentsOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(WriteFileAtomic, ReplacesTheFileAndLeavesNoTemporary) {
  TempDir d;
  const fs::path f = d.path / "out.json";
  writeFileAtomic(f.string(), "old");
  writeFileAtomic(f.string(), std::string(100000, 'x'));
  EXPECT_EQ(contentsOf(f), std::string(100000, 'x'));
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()), 1);
}

// (A full disk: tests/app/hardening_test.sh, full_disk_keeps_old_files, with ulimit -f.)
TEST(WriteFileAtomic, AFailureNamesTheReason) {
  TempDir d;
  const fs::path f = d.path / "missing" / "out.json";
  try {
    writeFileAtomic(f.string(), "x");
    ADD_FAILURE() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos)
        << e.what();
  }
}

TEST(TempFileGuard, RegisteredFilesAreRemovedAsBySignalHandlers) {
  TempDir d;
  const fs::path a = d.path / "a.tmp", b = d.path / "b.tmp";
  std::ofstream(a) << "a";
  std::ofstream(b) << "b";
  {
    const TempFileGuard ga(a.string());
    removeRegisteredTempFiles();
    EXPECT_FALSE(fs::exists(a));
    EXPECT_TRUE(fs::exists(b));  // never registered
  }
  std::ofstream(a) << "a";
  removeRegisteredTempFiles();  // the guard is gone: nothing registered
  EXPECT_TRUE(fs::exists(a));
}

TEST(Magnitudes, TheRangesOfLengthsCoordinatesMassesAndDensities) {
  using namespace magnitudes;
  EXPECT_EQ(lengthProblem(kMinLength), "");
  EXPECT_EQ(lengthProblem(kMaxLength), "");
  EXPECT_EQ(lengthProblem(1e-100), "must be between 0.0001 and 1000 m, got 1e-100");
  EXPECT_NE(lengthProblem(std::nan("")), "");
  EXPECT_EQ(coordinateProblem(-kMaxCoordinate), "");
  EXPECT_EQ(coordinateProblem(1e308), "must be between -10000 and 10000 m, got 1e+308");
  EXPECT_EQ(massProblem(0.5), "");
  EXPECT_NE(massProblem(1e308), "");
  EXPECT_NE(massProblem(0), "");
  EXPECT_EQ(densityProblem(1000), "");
  EXPECT_NE(densityProblem(1e300), "");
}

}  // namespace
}  // namespace lgp
