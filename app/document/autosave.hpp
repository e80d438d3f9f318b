// Work survives a crash: the open composition is saved now and then to a
// recovery file of its own, and the next start offers what a session that
// did not end cleanly left there (as Blender's and SketchUp's autosave do).
//
// One recovery file per running composer, named by its process id, in the
// user's data folder ($ARCHCOLLAGE_AUTOSAVE_DIR, else
// $XDG_DATA_HOME/archcollage/autosave, else ~/.local/share/archcollage/autosave).
// Each save is atomic (tools::write_file_atomically), so a crash during one
// leaves the previous. A session that ends normally removes its file; a
// file whose process is gone is what a crash left, and is offered.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "composition.hpp"

namespace app {

/// The folder recovery files go in (see the header comment). Not created here.
[[nodiscard]] std::filesystem::path autosave_folder();

struct AutosavePolicy {
  std::size_t edits = 5;                       ///< save after this many changes of the document...
  std::chrono::seconds interval{30};           ///< ... or this long after the first unsaved change
};

/// The default policy, or what $ARCHCOLLAGE_AUTOSAVE_EDITS (a count) and
/// $ARCHCOLLAGE_AUTOSAVE_SECONDS say (for tests and for users who want it
/// more or less often); values that are not positive numbers are ignored.
[[nodiscard]] AutosavePolicy autosave_policy_from_environment();

/// What a session that did not end left behind.
struct RecoverableWork {
  std::filesystem::path file;                  ///< its recovery file
  std::optional<std::filesystem::path> document;  ///< the file it had open, if any
  std::filesystem::file_time_type saved_at;
  std::size_t instances = 0;
};

class Autosave {
 public:
  explicit Autosave(AutosavePolicy policy = {}, std::filesystem::path folder = autosave_folder());
  /// Removes this session's recovery file: the session ended as it should.
  ~Autosave();
  Autosave(const Autosave&) = delete;
  Autosave& operator=(const Autosave&) = delete;

  /// Call once a frame: `revision` is the undo stack's (UndoStack::revision),
  /// so noticing a change costs one comparison. Counts the changes and saves
  /// when the policy says so. `document_path` is what the document was opened
  /// from or saved as. A failure to save is returned as a message (the
  /// session goes on), else nothing.
  std::optional<std::string> tick(const Composition& doc, std::uint64_t revision,
                                  const std::optional<std::filesystem::path>& document_path);
  /// The document at `revision` was saved by the user, or replaced by another
  /// (a new undo stack: revision 0): nothing to recover until it changes again.
  void saved(std::uint64_t revision);
  /// Saves now, whatever the policy says.
  std::optional<std::string> flush(const Composition& doc, const std::optional<std::filesystem::path>& document_path);

  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  [[nodiscard]] std::size_t saves() const { return saves_; }

 private:
  void remove_file();

  AutosavePolicy policy_;
  std::filesystem::path folder_, file_;
  std::optional<std::uint64_t> last_revision_;
  std::size_t changes_ = 0;
  std::optional<std::chrono::steady_clock::time_point> first_change_;
  std::size_t saves_ = 0;
};

/// Recovery files in `folder` whose sessions are gone, newest first. Files
/// that cannot be read are left out (and left alone).
[[nodiscard]] std::vector<RecoverableWork> find_recoverable_work(const std::filesystem::path& folder = autosave_folder());

/// The composition a recovery file holds. \throw as load_composition.
[[nodiscard]] Composition load_recovered(const RecoverableWork& work);

/// Removes a recovery file (after it was recovered or declined).
void discard_recoverable(const RecoverableWork& work);

}  // namespace app
