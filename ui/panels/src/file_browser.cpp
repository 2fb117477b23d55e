#include "lgp/ui/file_browser.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "lgp/ui/text_fit.hpp"

namespace lgp::ui {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& name, const std::string& ext) {
  if (name.size() < ext.size()) return false;
  for (std::size_t i = 0; i < ext.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(name[name.size() - ext.size() + i])) !=
        std::tolower(static_cast<unsigned char>(ext[i])))
      return false;
  return true;
}

}  // namespace

std::vector<BrowserEntry> listDirectory(const std::string& dir,
                                        const std::vector<std::string>& extensions,
                                        std::string* error) {
  std::vector<BrowserEntry> dirs, files;
  std::error_code ec;
  fs::directory_iterator it(dir.empty() ? "." : dir, fs::directory_options::skip_permission_denied,
                            ec);
  if (ec) {
    if (error) *error = "cannot read the directory '" + dir + "': " + ec.message();
    return {};
  }
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) {
      dirs.push_back({name, true});
    } else if (std::any_of(extensions.begin(), extensions.end(),
                           [&](const std::string& x) { return endsWith(name, x); })) {
      files.push_back({name, false});
    }
  }
  auto byName = [](const BrowserEntry& a, const BrowserEntry& b) { return a.name < b.name; };
  std::sort(dirs.begin(), dirs.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  dirs.insert(dirs.end(), files.begin(), files.end());
  if (error) error->clear();
  return dirs;
}

bool fileBrowser(const char* title, bool* open, std::string& dir,
                 const std::vector<std::string>& extensions, std::string* picked) {
  if (!*open) return false;
  std::error_code ec;
  if (dir.empty()) dir = fs::current_path(ec).string();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(
      ImVec2(std::min(560.f, display.x - 20.f), std::min(420.f, display.y - 20.f)),
      ImGuiCond_Appearing);
  bool done = false;
  if (ImGui::Begin(title, open, ImGuiWindowFlags_NoCollapse)) {
    const fs::path here = fs::absolute(dir, ec).lexically_normal();
    textWrappedf("%s", here.string().c_str());
    if (ImGui::Button("Up") && here.has_parent_path()) dir = here.parent_path().string();
    if (extensions.empty()) {
      ImGui::SameLine();
      if (ImGui::Button("Use this directory")) {
        *picked = here.string();
        done = true;
        *open = false;
      }
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) *open = false;
    std::string error;
    const std::vector<BrowserEntry> entries = listDirectory(here.string(), extensions, &error);
    if (!error.empty()) ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "%s", error.c_str());
    if (ImGui::BeginChild("entries", ImVec2(0, 0), true)) {
      for (const BrowserEntry& e : entries) {
        const std::string label = e.directory ? e.name + "/" : e.name;
        if (ImGui::Selectable(label.c_str())) {
          if (e.directory) {
            dir = (here / e.name).string();
          } else {
            *picked = (here / e.name).string();
            done = true;
            *open = false;
          }
        }
      }
      if (entries.empty() && error.empty())
        ImGui::TextDisabled(extensions.empty() ? "(no subdirectories)"
                                               : "(no subdirectories and no files of this kind)");
    }
    ImGui::EndChild();
  }
  ImGui::End();
  return done;
}

}  // namespace lgp::ui
