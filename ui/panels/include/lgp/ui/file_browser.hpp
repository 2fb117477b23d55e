#pragma once
// A small file browser (an ImGui window) for the Load field and the export directory: the
// directories and the files of the wanted kinds in one directory, sorted, directories first;
// a click on a directory opens it, on a file picks it. Written here rather than taken from a
// library: Debian 12 packages none for Dear ImGui, and the workbench needs about this much.

#include <string>
#include <vector>

namespace lgp::ui {

struct BrowserEntry {
  std::string name;  // the file name, no directory
  bool directory = false;
};

/// The entries of `dir`: subdirectories, then the files whose names end in one of `extensions`
/// (case-insensitive; empty: no files), each group sorted by name; hidden entries (".x") left
/// out. Sets `*error` (and returns nothing) when the directory cannot be read.
std::vector<BrowserEntry> listDirectory(const std::string& dir,
                                        const std::vector<std::string>& extensions,
                                        std::string* error);

/// The browser window, while `*open`. `dir` is the directory shown (the user moves it).
/// Files mode (`extensions` non-empty): returns true when a file was clicked, its path in
/// `*picked`. Directory mode (empty): returns true when "Use this directory" was pressed,
/// `*picked` = dir. Closing the window (or Cancel) sets `*open` false.
bool fileBrowser(const char* title, bool* open, std::string& dir,
                 const std::vector<std::string>& extensions, std::string* picked);

}  // namespace lgp::ui
