#include "lgp/core/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "lgp/core/error.hpp"

namespace lgp {

std::string describeNonRegularFile(const std::string& path) {
  // stat, not open: opening a FIFO for reading blocks until a writer comes.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return "does not exist";
    return std::string("cannot be accessed (") + std::strerror(errno) + ")";
  }
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode)) return "is a character device, not a regular file";
  if (S_ISBLK(st.st_mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

void requireRegularFile(const std::string& path, const std::string& what, const std::string& hint) {
  const std::string is = describeNonRegularFile(path);
  if (is.empty()) return;
  std::string msg = what + " " + is;
  if (is == "does not exist" && !hint.empty()) msg += " (" + hint + ")";
  throw InputError(path, 0, 0, "", msg);
}

std::string formatBytes(std::size_t bytes) {
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  if (bytes < 1024 * 1024) return std::to_string(bytes / 1024) + " KB";
  return std::to_string(bytes / (1024 * 1024)) + " MB";
}

std::string printable(std::string_view s, std::size_t maxChars) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (out.size() >= maxChars) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    }
  }
  return out;
}

std::string tooLargeMessage(std::size_t bytes, std::size_t maxBytes) {
  std::string size = formatBytes(bytes), limit = formatBytes(maxBytes);
  if (size == limit) {  // 8 MB and a byte: the exact counts say why
    size = std::to_string(bytes) + " bytes";
    limit = std::to_string(maxBytes) + " bytes (" + limit + ")";
  }
  return "the file is " + size + "; the limit is " + limit;
}

void checkText(std::string_view text, const std::string& file, std::size_t maxBytes) {
  if (text.size() > maxBytes) {
    throw InputError(file, 0, 0, "", tooLargeMessage(text.size(), maxBytes));
  }
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 || c == '\t' || c == '\n' || c == '\r' || c == '\f') continue;
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02x", c);
    throw InputError(
        file, 0, 0, "",
        std::string("is not a text file (byte ") + buf + " at offset " + std::to_string(i) + ")");
  }
}

std::string readTextFile(const std::string& path, std::size_t maxBytes, const std::string& what) {
  requireRegularFile(path, what);
  struct stat st {};
  const std::size_t size =
      ::stat(path.c_str(), &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
  if (size > maxBytes) {
    throw InputError(path, 0, 0, "", tooLargeMessage(size, maxBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", what + " cannot be opened for reading");
  // One byte more than stat said: a file that grew since is cut there, then checked.
  std::string text(size + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw InputError(path, 0, 0, "", what + " cannot be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  checkText(text, path, maxBytes);
  return text;
}

}  // namespace lgp
