// Choosing a file in the composer: a folder's listing to click through, above
// a path field that can still be typed into (a new file's name, when saving).
// Dear ImGui has no file dialog, and a person should not have to know a
// model's full path by heart to open it.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <optional>
#include <utility>
#include <span>
#include <string>
#include <vector>

#include "autosave.hpp"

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

/// The composer's file panel: File > Open, Save as and Export bring up a
/// FileBrowser in a popup for one purpose ("open", "save", "export", or
/// "collage-target": a model file as the Collage window's target), and
/// OK carries it out; also the questions about documents: "discard unsaved
/// changes?" that New, Open and closing the window ask first, and "recover
/// unsaved work?" after a session that did not end (autosave.hpp). The composer carries out what is
/// asked (it owns the document) once every panel is drawn.
class FilePanel {
 public:
  /// What waits on the "discard unsaved changes?" question.
  enum class Pending { none, new_document, open, close };
  using CarryOut = std::function<void(const std::string& purpose, const std::filesystem::path& path)>;
  using Report = std::function<void(const std::string& message, bool error)>;

  /// Brings up the panel for `purpose` in `folder`, the field holding a
  /// name made from the document's (`document`, when it has a file).
  /// \throw std::invalid_argument for another purpose.
  void show(const std::string& purpose, const std::filesystem::path& folder,
            const std::optional<std::filesystem::path>& document);
  /// The file panel while it is up, else null.
  [[nodiscard]] FileBrowser* browser() { return purpose_.empty() ? nullptr : &browser_; }
  /// OK: `carry_out(purpose, chosen path)`; the panel closes when that
  /// worked, else `report` says why and it stays up.
  void confirm(const CarryOut& carry_out, const Report& report);
  /// Where a file panel was last used.
  [[nodiscard]] const std::optional<std::filesystem::path>& last_folder() const { return last_folder_; }

  /// Asks "discard unsaved changes?" before `what`.
  void ask_discard(Pending what) {
    pending_ = what;
    ask_discard_ = what != Pending::none;
  }
  /// Sets what waits without asking (nothing is unsaved); take it with take_pending.
  void set_pending(Pending what) { pending_ = what; }
  [[nodiscard]] Pending take_pending() { return std::exchange(pending_, Pending::none); }
  [[nodiscard]] bool asking_to_discard() const { return pending_ != Pending::none; }
  /// The answer: what to carry out now (none when not discarding).
  [[nodiscard]] Pending answer_discard(bool discard);

  struct Asked {
    bool confirm = false;          ///< OK was pressed (or a file double-clicked)
    std::optional<bool> discard;   ///< the question was answered
    std::optional<bool> recover;   ///< recover (true) or discard (false) the offered work
  };
  /// The popups; `status` is shown in the file panel when it is an error;
  /// `offered`: the unsaved work to offer, if any.
  [[nodiscard]] Asked build(const std::string& status, bool status_error, const RecoverableWork* offered);

 private:
  FileBrowser browser_;
  std::string purpose_;        // "open", "save", "export", "collage-target"; empty while no file panel is up
  bool open_popup_ = false;    // open the file panel at the next frame
  bool close_popup_ = false;   // the file panel's choice was carried out
  std::optional<std::filesystem::path> last_folder_;
  Pending pending_ = Pending::none;
  bool ask_discard_ = false;
  bool close_discard_popup_ = false;
};

}  // namespace app
