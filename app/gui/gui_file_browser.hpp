// Choosing a file in the composer: a folder's listing to click through, above
// a path field that can still be typed into (a new file's name, when saving).
// Dear ImGui has no file dialog, and a person should not have to know a
// model's full path by heart to open it.
#pragma once

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace app {

struct FolderEntry {
  std::string name;
  bool is_folder = false;
};

/// What someone choosing a file with one of `extensions` (lower case, with
/// the dot; empty: any file) wants to see of `folder`: its sub-folders, then
/// those files, each sorted by name ignoring case; hidden entries (a leading
/// dot) and entries that cannot be examined left out.
/// \throw std::runtime_error naming the folder when it cannot be listed.
[[nodiscard]] std::vector<FolderEntry> list_folder(const std::filesystem::path& folder,
                                                   std::span<const std::string> extensions);

class FileBrowser {
 public:
  /// Starts at `folder` (made absolute; its listing read now) with `name` in
  /// the path field. A folder that cannot be listed is said in the panel.
  void show(const std::filesystem::path& folder, const std::string& name, std::vector<std::string> extensions);
  /// What opening an entry of the listing does (a double click; a single
  /// click does it for a file): "..", up a folder; a folder, into it; a
  /// file, its name into the path field.
  void pick(const std::string& name);
  /// The path the field names; a relative one is taken in the folder shown.
  [[nodiscard]] std::filesystem::path chosen() const;
  [[nodiscard]] const std::filesystem::path& folder() const { return folder_; }
  [[nodiscard]] const std::vector<FolderEntry>& entries() const { return entries_; }
  /// Draws the folder, its listing and the path field. True when the user
  /// has chosen: a file double-clicked, or Enter in the field.
  bool build(float width, float listing_height);

 private:
  void enter(const std::filesystem::path& folder);

  std::filesystem::path folder_;
  std::vector<FolderEntry> entries_;
  std::string error_;  // why the folder could not be listed
  std::string marked_folder_;  // clicked once; a double click enters it
  std::vector<std::string> extensions_;
  std::array<char, 1024> field_{};
};

}  // namespace app
