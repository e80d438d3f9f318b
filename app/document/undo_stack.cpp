#include "undo_stack.hpp"

#include <algorithm>

namespace app {

void UndoStack::apply(const Command& command) {
  CompositionState before = doc_.state();
  CompositionState after = before;
  command.edit(after);
  doc_.replace_state(after);  // validates; throws before anything changed
  done_.push_back({command.name, std::move(before), std::move(after)});
  undone_.clear();
  ++revision_;
}

void UndoStack::undo() {
  if (done_.empty()) return;
  Entry e = std::move(done_.back());
  done_.pop_back();
  doc_.replace_state(e.before);
  undone_.push_back(std::move(e));
  ++revision_;
}

void UndoStack::redo() {
  if (undone_.empty()) return;
  Entry e = std::move(undone_.back());
  undone_.pop_back();
  doc_.replace_state(e.after);
  done_.push_back(std::move(e));
  ++revision_;
}

std::optional<std::string> UndoStack::undo_name() const {
  return done_.empty() ? std::nullopt : std::optional(done_.back().name);
}

std::optional<std::string> UndoStack::redo_name() const {
  return undone_.empty() ? std::nullopt : std::optional(undone_.back().name);
}

namespace {

Instance& find_in(CompositionState& s, InstanceId id) {
  for (Instance& i : s.instances)
    if (i.id == id) return i;
  throw CompositionError("the composition has no instance " + std::to_string(id));
}

}  // namespace

Command add_instance(const std::string& component_hash, const std::string& name, const tools::Transform& transform) {
  return {"Add " + name, [=](CompositionState& s) {
            Instance i;
            i.id = s.next_id++;
            i.component = component_hash;
            i.name = name;
            i.transform = transform;
            i.master = s.active_master;
            s.instances.push_back(i);
            s.active_master = i.id;
          }};
}

Command remove_instance(InstanceId id) {
  return {"Remove instance " + std::to_string(id), [=](CompositionState& s) {
            const Instance removed = find_in(s, id);
            for (Instance& i : s.instances)
              if (i.master == id) i.master = removed.master;
            if (s.active_master == id) s.active_master = removed.master;
            std::erase_if(s.instances, [&](const Instance& i) { return i.id == id; });
          }};
}

Command move_with_slaves(InstanceId id, const tools::Transform& transform) {
  return {"Move instance " + std::to_string(id), [=](CompositionState& s) {
            Instance& moved = find_in(s, id);
            const tools::Transform from = moved.transform;
            moved.transform = transform;
            for (InstanceId d : descendants_of(s, id)) {
              Instance& slave = find_in(s, d);
              slave.transform = carried_pose(from, transform, slave.transform);
            }
          }};
}

Command make_master(InstanceId id) {
  return {"Make instance " + std::to_string(id) + " the master", [=](CompositionState& s) {
            (void)find_in(s, id);
            s.active_master = id;
          }};
}

Command set_master(InstanceId slave, std::optional<InstanceId> master) {
  return {"Link instance " + std::to_string(slave), [=](CompositionState& s) {
            if (master) (void)find_in(s, *master);
            find_in(s, slave).master = master;
          }};
}

Command swap_roles(InstanceId slave) {
  return {"Swap master and slave", [=](CompositionState& s) {
            Instance& sl = find_in(s, slave);
            if (!sl.master) throw CompositionError("instance " + std::to_string(slave) + " has no master to swap with");
            const InstanceId old_master = *sl.master;
            Instance& ma = find_in(s, old_master);
            const std::optional<InstanceId> grand = ma.master;
            // The old master's other slaves stay with it; the slave takes its place.
            sl.master = grand;
            ma.master = slave;
            if (s.active_master == old_master) s.active_master = slave;
          }};
}

Command set_texture(InstanceId id, const std::string& texture) {
  return {"Paint instance " + std::to_string(id), [=](CompositionState& s) { find_in(s, id).texture = texture; }};
}

Command set_deformations(InstanceId id, const Deformations& deformations) {
  return {"Deform instance " + std::to_string(id),
          [=](CompositionState& s) { find_in(s, id).deformations = deformations; }};
}

Command rename_instance(InstanceId id, const std::string& name) {
  return {"Rename instance " + std::to_string(id), [=](CompositionState& s) { find_in(s, id).name = name; }};
}

}  // namespace app
