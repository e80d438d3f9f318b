#include "gui_composer.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "add_placement.hpp"
#include "composition_geometry.hpp"
#include "gui_menu.hpp"

namespace app {

Composer::Composer(engine::Context& context, engine::Window& window, ComponentLibrary library)
    : context_(context),
      window_(window),
      library_(std::move(library)),
      undo_(std::make_unique<UndoStack>(doc_)),
      geometry_(
          context_, doc_, [this](std::unique_ptr<engine::GpuMesh> mesh) { retire(std::move(mesh)); },
          [this](const std::string& message, bool error) { report(message, error); }),
      tools_{context_,
             window_,
             library_,
             doc_,
             geometry_,
             [this](const Command& command) { apply(command); },
             [this](const std::string& message, bool error) { report(message, error); },
             [this](const Instance& inst) { return paint_.shown_paint(inst); },
             [this](std::unique_ptr<engine::GpuMesh> mesh) { retire(std::move(mesh)); },
             [this] { view_.frame_later(); }},
      palette_(tools_),
      paint_(tools_),
      drag_(tools_),
      deform_(tools_),
      inspector_(tools_, paint_, drag_, deform_),
      collage_(tools_),
      view_(tools_, paint_, drag_, deform_, collage_) {}

// Teardown: the meshes and textures the tools own go now, so nothing may still draw them.
Composer::~Composer() { context_.wait_idle(); }

SegmentPanel& Composer::segment_panel() {
  if (!segment_) segment_ = std::make_unique<SegmentPanel>(context_, library_, start_folder());
  segment_open_ = true;
  return *segment_;
}

// Panel buttons run while the frame's commands are being recorded, so a GPU
// mesh that an edit replaces may already be bound, and the frame before may
// still be drawing it: the window's deletion queue destroys it once the
// frames that may use it are done.
void Composer::retire(std::unique_ptr<engine::GpuMesh> mesh) { window_.retire(std::move(mesh)); }

void Composer::report(const std::string& message, bool error) {
  status_ = message;
  status_error_ = error;
  if (error) std::cerr << "archcollage gui: " << message << "\n";
}

void Composer::apply(const Command& command) {
  undo_->apply(command);
  report(command.name);
}

// --- documents --------------------------------------------------------------

void Composer::replace_document(Composition doc, std::optional<std::filesystem::path> path) {
  drag_.cancel();
  deform_.end();
  selected_.reset();
  geometry_.clear();
  doc_ = std::move(doc);
  undo_ = std::make_unique<UndoStack>(doc_);
  undo_->mark_saved();
  autosave_.saved(undo_->revision());
  path_ = std::move(path);
  view_.frame_later();
}

void Composer::recover() {
  if (recoverable_.empty()) throw std::runtime_error("there is no unsaved work to recover");
  const RecoverableWork work = recoverable_.front();
  replace_document(load_recovered(work), work.document);
  undo_->mark_unsaved();  // recovered work is not in any file yet
  // Safe in this session's own recovery file before the old one goes.
  if (const auto failed = autosave_.flush(doc_, path_)) report(*failed, true);
  for (const RecoverableWork& w : recoverable_) discard_recoverable(w);
  recoverable_.clear();
  report("Recovered unsaved work (" + std::to_string(doc_.instances().size()) + " parts): save it to keep it");
}

void Composer::decline_recovery() {
  for (const RecoverableWork& w : recoverable_) discard_recoverable(w);
  recoverable_.clear();
}

void Composer::new_document() {
  replace_document(Composition(), std::nullopt);
  report("New composition");
}

void Composer::open(const std::filesystem::path& path) { open(load_composition(path), path); }

void Composer::open(Composition doc, const std::filesystem::path& path) {
  replace_document(std::move(doc), path);
  report("Opened " + path.string());
  if (const auto notes = unknown_paint_notes(doc_); !notes.empty())
    report(notes[0] + (notes.size() > 1 ? " (and " + std::to_string(notes.size() - 1) + " more)" : std::string()), true);
}

void Composer::save(const std::filesystem::path& path) {
  save_composition(doc_, path);
  undo_->mark_saved();
  autosave_.saved(undo_->revision());
  path_ = path;
  report("Saved " + path.string());
}

void Composer::export_model(const std::filesystem::path& path) {
  export_composition(doc_, path);
  report("Exported " + path.string());
}

// --- editing -----------------------------------------------------------------

InstanceId Composer::add_component(std::int64_t component_id) {
  const ComponentSummary summary = library_.summary(component_id);
  ComponentAsset asset = make_component_asset(summary.name, summary.label, component_id, library_.mesh(component_id),
                                              library_.textures(summary.model_id));
  const std::shared_ptr<const tools::PolygonMesh> mesh = asset.mesh;
  const std::string hash = doc_.add_asset(std::move(asset));
  // Held a little off the face it lands on, so it reads as not yet attached.
  const tools::Transform placement =
      place_added_part(doc_, &library_, component_id, summary.label, *mesh, 0.05).transform;
  const InstanceId id = doc_.state().next_id;
  apply(add_instance(hash, summary.name, placement));
  selected_ = id;
  view_.frame_later();  // show the new part too
  return id;
}

void Composer::select(std::optional<InstanceId> id) {
  if (id) (void)doc_.instance(*id);
  selected_ = id;
}

void Composer::make_master(InstanceId id) { apply(app::make_master(id)); }

void Composer::swap_with_master(InstanceId id) {
  if (!doc_.instance(id).master) throw CompositionError("instance " + std::to_string(id) + " has no master");
  apply(swap_roles(id));
}

void Composer::turn(InstanceId id, double degrees) {
  Command c = move_with_slaves(id, turned_in_place(doc_, id, tools::Vec3(0, 1, 0), degrees));
  c.name = "Turn " + doc_.instance(id).name;
  apply(c);
}

void Composer::scale(InstanceId id, double factor) {
  Command c = move_with_slaves(id, scaled_in_place(doc_, id, factor));
  c.name = "Scale " + doc_.instance(id).name;
  apply(c);
}

void Composer::remove(InstanceId id) {
  apply(remove_instance(id));
  if (selected_ == id) selected_.reset();
}

void Composer::undo() {
  if (!undo_->can_undo()) return;
  const std::string name = *undo_->undo_name();
  drag_.cancel();
  deform_.end();
  undo_->undo();
  if (selected_ && !doc_.find(*selected_)) selected_.reset();
  report("Undid " + name);
}

void Composer::redo() {
  if (!undo_->can_redo()) return;
  const std::string name = *undo_->redo_name();
  drag_.cancel();
  deform_.end();
  undo_->redo();
  if (selected_ && !doc_.find(*selected_)) selected_.reset();
  report("Redid " + name);
}

void Composer::begin_drag() {
  if (!selected_) throw CompositionError("nothing is selected to drag");
  drag_.begin(*selected_);
}

void Composer::drag_to(const tools::Vec3& offset) {
  if (!drag_.dragging()) begin_drag();
  drag_.drag_to(offset);
}

void Composer::begin_deform(InstanceId id, tools::PolygonMesh::Index face) {
  deform_.begin(id, face);
  tool_ = ComposerTool::deform;
  paint_.set_texture_mode(false);
  selected_ = id;
}

void Composer::carry_out(const Inspector::Edit& edit) {
  using What = Inspector::Edit::What;
  switch (edit.what) {
    case What::make_master: make_master(edit.id); break;
    case What::swap_with_master: swap_with_master(edit.id); break;
    case What::snap_to_master: snap_to_master(edit.id); break;
    case What::remove: remove(edit.id); break;
    case What::turn: turn(edit.id, edit.amount); break;
    case What::scale: scale(edit.id, edit.amount); break;
  }
}

// --- the frame --------------------------------------------------------------------

void Composer::update_scene() {
  if (const auto failed = autosave_.tick(doc_, undo_->revision(), path_)) report(*failed, true);
  (void)collect_collage();
  view_.update(selected_);
}

// --- mouse and keys -------------------------------------------------------------------

void Composer::mouse_button(engine::MouseButton button, bool pressed, glm::vec2 cursor, int mods) {
  cursor_ = cursor;
  if (button != engine::MouseButton::Left) return;
  try {
    if (!pressed) {
      if (drag_.dragging()) drag_.end();
      deform_.mouse_released();
    } else if (!ImGui::GetIO().WantCaptureMouse) {
      mouse_pressed(cursor, mods);
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

void Composer::mouse_pressed(glm::vec2 cursor, int mods) {
  // In deform mode a central control point near the cursor takes the click.
  if (tool_ == ComposerTool::deform && !paint_.texture_mode() &&
      deform_.mouse_pressed(cursor, (mods & GLFW_MOD_CONTROL) != 0))
    return;
  const auto hit = view_.pick(cursor);
  if (paint_.texture_mode()) {
    if (hit) paint_.clicked(hit->first);
    return;
  }
  if (tool_ == ComposerTool::deform) {
    if (hit) begin_deform(hit->first, hit->second.face);
    return;
  }
  selected_ = hit ? std::optional(hit->first) : std::nullopt;
  if (!hit) return;
  const Instance& inst = doc_.instance(hit->first);
  drag_.begin_by_mouse(inst.id, inst.transform.apply_point(hit->second.point), (mods & GLFW_MOD_SHIFT) != 0);
}

void Composer::mouse_moved(glm::vec2 cursor) {
  if (cursor == cursor_) return;
  cursor_ = cursor;
  try {
    if (!drag_.mouse_moved(cursor)) (void)deform_.mouse_moved(cursor);
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

void Composer::key(int key, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  if (ImGui::GetIO().WantCaptureKeyboard) return;
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
  try {
    if (ctrl && key == GLFW_KEY_Z && shift) redo();
    else if (ctrl && key == GLFW_KEY_Z) undo();
    else if (ctrl && key == GLFW_KEY_Y) redo();
    else if (ctrl && key == GLFW_KEY_S) {
      if (path_) save(*path_);
      else ask_for_path("save");
    } else if (key == GLFW_KEY_DELETE && selected_) remove(*selected_);
    // The selected part's buttons, on keys: R turns it a quarter (Shift: the
    // other way), + and - size it, S snaps it onto its master, M makes it the master.
    else if (selected_ && !ctrl && key == GLFW_KEY_R) turn(*selected_, shift ? -90.0 : 90.0);
    else if (selected_ && !ctrl && (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD)) scale(*selected_, 1.1);
    else if (selected_ && !ctrl && (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT)) scale(*selected_, 1.0 / 1.1);
    else if (selected_ && !ctrl && key == GLFW_KEY_S) snap_to_master(*selected_);
    else if (selected_ && !ctrl && key == GLFW_KEY_M) make_master(*selected_);
    else if (key == GLFW_KEY_ESCAPE) {
      if (drag_.dragging()) drag_.cancel();
      else if (deform_.active()) deform_.end();
      else selected_.reset();
    }
  } catch (const std::exception& e) {
    report(e.what(), true);
  }
}

// --- the file panel and unsaved changes ---------------------------------------------------

std::filesystem::path Composer::start_folder() const {
  // Where the document is, else where a file panel was last, else here.
  return path_ ? path_->parent_path() : files_.last_folder().value_or(std::filesystem::current_path());
}

void Composer::ask_for_path(const std::string& purpose) {
  files_.show(purpose, start_folder(), path_);
  status_error_ = false;
}

void Composer::confirm_path() {
  files_.confirm(
      [this](const std::string& purpose, const std::filesystem::path& p) {
        if (purpose == "open") open(p);
        else if (purpose == "collage-target") {
          collage_.panel().set_target_file(p);
          collage_.panel().set_target(CollageTargetKind::model_file);
        }
        else if (purpose == "export") export_model(p);
        else save(p);
      },
      [this](const std::string& message, bool error) { report(message, error); });
}

void Composer::request(FilePanel::Pending what) {
  if (what == FilePanel::Pending::none) return;
  if (undo_->modified()) files_.ask_discard(what);
  else run(what);
}

void Composer::run(FilePanel::Pending what) {
  using Pending = FilePanel::Pending;
  if (what == Pending::new_document) new_document();
  if (what == Pending::open) ask_for_path("open");
  if (what == Pending::close) {
    close_confirmed_ = true;
    glfwSetWindowShouldClose(window_.glfw_window(), GLFW_TRUE);
  }
}

bool Composer::confirm_close() {
  if (close_confirmed_ || !undo_->modified()) return true;
  request(FilePanel::Pending::close);
  return false;
}

// --- panels -------------------------------------------------------------------------------

// Each panel is drawn whole (its ImGui scopes closed however it is left);
// the edits its buttons ask for are carried out after it, so an edit that
// throws is reported and the next frame is drawn as usual.
void Composer::build_ui() {
  auto guarded = [this](auto&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      report(e.what(), true);
    }
  };
  guarded([&] { build_menu(); });
  std::optional<std::int64_t> add;
  guarded([&] { add = palette_.build(); });
  std::optional<Inspector::Edit> edit;
  guarded([&] { edit = inspector_.build(tool_, selected_, status_, status_error_); });
  guarded([&] {
    if (collage_.build(selected_)) ask_for_path("collage-target");
  });
  if (segment_open_ && segment_)
    guarded([&] {
      if (const auto added = segment_->build(&segment_open_)) {
        library_changed(*added);
        report("the palettes now hold the new model's components");
      }
    });
  FilePanel::Asked asked;
  guarded([&] { asked = files_.build(status_, status_error_, recoverable_.empty() ? nullptr : &recoverable_.front()); });
  if (add) guarded([&] { add_component(*add); });
  if (edit) guarded([&] { carry_out(*edit); });
  if (asked.confirm) confirm_path();
  if (asked.discard) guarded([&] { answer_discard(*asked.discard); });
  if (asked.recover) answer_recovery(*asked.recover);
}

void Composer::build_menu() {
  using What = MenuChoice::What;
  const MenuChoice choice = build_main_menu({path_ ? path_->filename().string() : std::string("untitled"),
                                             undo_->modified(), undo_->undo_name(), undo_->redo_name(),
                                             window_.render_options.style});
  switch (choice.what) {
    case What::none: break;
    case What::new_document: request_new_document(); break;
    case What::open: request(FilePanel::Pending::open); break;
    case What::save:
      if (path_) save(*path_);
      else ask_for_path("save");
      break;
    case What::save_as: ask_for_path("save"); break;
    case What::export_model: ask_for_path("export"); break;
    case What::segment: (void)segment_panel(); break;
    case What::collage: (void)collage_panel(); break;
    case What::quit: glfwSetWindowShouldClose(window_.glfw_window(), GLFW_TRUE); break;
    case What::undo: undo(); break;
    case What::redo: redo(); break;
    case What::frame_all: view_.frame_all(); break;
    case What::style: set_render_style(choice.style); break;
  }
}

void Composer::answer_recovery(bool recover_it) {
  if (!recover_it) return decline_recovery();
  try {
    recover();
  } catch (const std::exception& e) {
    report(e.what(), true);
    recoverable_.clear();
  }
}

}  // namespace app
