#include "lgp/core/file.hpp"

#include <unistd.h>

#include <cstdio>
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

void writeFileAtomic(const std::string& path, const std::string& contents) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  fs::path tmp = target;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, 0, 0, "output", "cannot open for writing");
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path, 0, 0, "output", "write failed");
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, 0, 0, "output", "cannot rename temporary file into place");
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
