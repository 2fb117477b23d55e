#include "assets.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "lgp/core/error.hpp"

namespace lgp::app {

std::string findTowerDomain() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates{fs::path("assets/domains/tower.pddl")};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    candidates.push_back(dir / "../../assets/domains/tower.pddl");
    candidates.push_back(dir / "../assets/domains/tower.pddl");
    candidates.push_back(dir / "../share/lgp/assets/domains/tower.pddl");
  }
  std::string tried;
  for (const fs::path& c : candidates) {
    if (fs::is_regular_file(c, ec)) return c.string();
    tried += (tried.empty() ? "" : ", ") + c.lexically_normal().string();
  }
  throw InputError("--domain", "no tower domain found (looked for " + tried +
                                   "); give the PDDL file with --domain PATH");
}

}  // namespace lgp::app
