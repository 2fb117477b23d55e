#include "lgp/core/file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "lgp/core/error.hpp"

namespace lgp {

namespace {

bool writable(const std::filesystem::path& p) { return access(p.c_str(), W_OK | X_OK) == 0; }

// A writable directory that exists, named in the message as the place `what` would go.
void checkParentDir(const std::filesystem::path& dir, const std::string& what,
                    const std::string& flag) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(flag, "the directory '" + dir.string() + "' of '" + what + "' does not exist");
  if (!writable(dir))
    throw InputError(flag,
                     "the directory '" + dir.string() + "' of '" + what + "' is not writable");
}

std::filesystem::path parentOf(const std::filesystem::path& p) {
  std::filesystem::path dir = p.parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

}  // namespace

void checkOutputFile(const std::string& file, const std::string& flag) {
  namespace fs = std::filesystem;
  if (file.empty()) return;
  const fs::path p(file);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st) || p.filename().empty())
    throw InputError(flag, "'" + file + "' is a directory; a file name is expected");
  if (fs::exists(st)) {
    if (!fs::is_regular_file(st))
      throw InputError(flag, "'" + file +
                                 "' exists and is not a regular file (a device, FIFO or socket); "
                                 "a file name is expected");
    if (access(p.c_str(), W_OK) != 0)
      throw InputError(flag, "'" + file + "' exists and is not writable");
  }
  checkParentDir(parentOf(p), file, flag);
}

void checkOutputDir(const std::string& dir, const std::string& flag, MissingDir missing) {
  namespace fs = std::filesystem;
  if (dir.empty()) return;
  const fs::path p(dir);
  std::error_code ec;
  const fs::file_status st = fs::status(p, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st))
      throw InputError(flag, "'" + dir + "' exists and is not a directory");
    if (!writable(p)) throw InputError(flag, "the directory '" + dir + "' is not writable");
    return;
  }
  if (missing == MissingDir::kReject)
    throw InputError(flag, "the directory '" + dir + "' does not exist");
  // "out/frames/" names the directory "out/frames": its parent is "out".
  const fs::path named = p.filename().empty() ? p.parent_path() : p;
  checkParentDir(parentOf(named), dir, flag);
}

namespace {

// The registry of temporary files: fixed slots, so that a signal handler can walk it without
// locks or allocation. A slot is 0 (free), 1 (being filled) or 2 (a path to remove).
constexpr int kTempSlots = 32;
constexpr std::size_t kTempPathMax = 4096;
std::atomic<int> gTempState[kTempSlots];
char gTempPath[kTempSlots][kTempPathMax];

[[noreturn]] void writeFailed(const std::string& path, const std::string& what, int err) {
  throw InputError(path, 0, 0, "output", what + ": " + std::strerror(err));
}

}  // namespace

TempFileGuard::TempFileGuard(const std::string& path) {
  if (path.size() + 1 > kTempPathMax) return;
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = 0;
    if (gTempState[i].compare_exchange_strong(expected, 1)) {
      std::memcpy(gTempPath[i], path.c_str(), path.size() + 1);
      gTempState[i].store(2);
      slot_ = i;
      return;
    }
  }
}

TempFileGuard::~TempFileGuard() {
  if (slot_ >= 0) gTempState[slot_].store(0);
}

void removeRegisteredTempFiles() noexcept {
  for (int i = 0; i < kTempSlots; ++i)
    if (gTempState[i].load() == 2) ::unlink(gTempPath[i]);
}

void writeFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const TempFileGuard guard(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) writeFailed(path, "cannot open '" + tmp + "' for writing", errno);
  auto fail = [&](const char* what, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    writeFailed(path, what, err);
  };
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("write failed", n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) fail("write failed (fsync)", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "write failed (close)", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, "cannot rename the temporary file into place", err);
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace lgp
