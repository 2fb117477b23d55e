#include "assets.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "lgp/core/error.hpp"

namespace lgp::app {

namespace {

// Candidates for assets/<relative>: the working directory's, then beside the executable.
std::string find(const std::string& relative, std::string* tried) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates{fs::path("assets") / relative};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    candidates.push_back(dir / "../../assets" / relative);
    candidates.push_back(dir / "../assets" / relative);
    candidates.push_back(dir / "../share/lgp/assets" / relative);
  }
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c.string();
    *tried += (tried->empty() ? "" : ", ") + c.lexically_normal().string();
  }
  return "";
}

}  // namespace

std::string findTowerDomain() {
  std::string tried;
  const std::string path = find("domains/tower.pddl", &tried);
  if (path.empty())
    throw InputError("--domain", "no tower domain found (looked for " + tried +
                                     "); give the PDDL file with --domain PATH");
  return path;
}

std::string findAsset(const std::string& relative, const std::string& field) {
  std::string tried;
  const std::string path = find(relative, &tried);
  if (path.empty())
    throw InputError(field, "no " + relative + " found (looked for " + tried +
                                "); give the file with " + field + " PATH");
  return path;
}

}  // namespace lgp::app
