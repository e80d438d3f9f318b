// Every edit of a composition is a named command on an undo stack.
//
// A command edits a copy of the document state; the stack validates the
// result (the master/slave links must stay a forest) before it replaces the
// document, and keeps the states before and after, so undo and redo restore
// the document exactly. States are small (component meshes are shared assets
// outside them), which is what makes whole-state snapshots the simple choice.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "composition.hpp"

namespace app {

struct Command {
  std::string name;  ///< shown in the Edit menu, e.g. "Snap tower onto base"
  std::function<void(CompositionState&)> edit;
};

class UndoStack {
 public:
  explicit UndoStack(Composition& doc) : doc_(doc) {}

  /// Applies the command. \throw CompositionError (document unchanged) when the edit is invalid.
  void apply(const Command& command);
  [[nodiscard]] bool can_undo() const { return !done_.empty(); }
  [[nodiscard]] bool can_redo() const { return !undone_.empty(); }
  void undo();
  void redo();
  [[nodiscard]] std::optional<std::string> undo_name() const;
  [[nodiscard]] std::optional<std::string> redo_name() const;
  /// True when the document changed since the last mark_saved().
  /// Counts the edits applied, undone and redone: a change of the document
  /// can be noticed by comparing one number, not the whole state.
  [[nodiscard]] std::uint64_t revision() const { return revision_; }
  [[nodiscard]] bool modified() const { return !saved_ || doc_.state() != *saved_; }
  void mark_saved() { saved_ = doc_.state(); }
  /// The document is in no file yet (recovered work): modified whatever is undone.
  void mark_unsaved() { saved_.reset(); }

 private:
  struct Entry {
    std::string name;
    CompositionState before, after;
  };
  Composition& doc_;
  std::vector<Entry> done_, undone_;
  std::optional<CompositionState> saved_;
  std::uint64_t revision_ = 0;
};

// --- the commands ----------------------------------------------------------
// Each returns a Command; none touches the document until UndoStack::apply.

/// Adds an instance of a registered component. As in the paper, the new
/// instance becomes the slave of the active master (if any) and then the
/// active master itself, so loading parts one after another builds a chain.
Command add_instance(const std::string& component_hash, const std::string& name, const tools::Transform& transform);
/// Removes an instance; its slaves are handed to its own master.
Command remove_instance(InstanceId id);
/// Moves an instance and carries its whole subtree of slaves along (see
/// carried_pose), so that a stack of snapped parts moves, turns and snaps as one.
Command move_with_slaves(InstanceId id, const tools::Transform& transform);
/// Makes `id` the active master: the next loaded instance becomes its slave.
Command make_master(InstanceId id);
/// Links `slave` under `master` (or detaches it with nullopt).
Command set_master(InstanceId slave, std::optional<InstanceId> master);
/// Swaps the roles of a slave and its master: the slave takes the master's
/// place in the hierarchy and the old master becomes its slave.
Command swap_roles(InstanceId slave);
Command set_texture(InstanceId id, const std::string& texture);
Command set_deformations(InstanceId id, const Deformations& deformations);
Command rename_instance(InstanceId id, const std::string& name);

}  // namespace app
