// The interactive composer (paper section 3.3): palettes, placing and
// snapping components, texture mode and face deformation, in one window.
//
// The composer keeps the document, the undo stack and the frame loop; each
// thing the user works with is its own class with its own state, handed
// what it needs (ToolContext, gui_tool_context.hpp): the palette
// (gui_palette), the inspector (gui_inspector), the drag-and-snap tool
// (gui_drag_tool), the deform tool (gui_deform_tool), the paint tool
// (gui_paint_tool), the Segment window (gui_segment), the file panel
// (gui_file_browser) and the Collage window (gui_collage).
//
// Every edit goes through the UndoStack as a Command. Interaction state that
// is not yet an edit (a drag in progress, a deformation being shaped) lives
// in its tool and is drawn as an override of the document, then committed as
// ONE command on release, so undo steps match what the user did.
//
// The same actions drive the mouse/ImGui interface and the --script lines,
// so a scripted test exercises the code paths a user does.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autosave.hpp"
#include "component_library.hpp"
#include "composition.hpp"
#include "engine/engine.hpp"
#include "gui_collage.hpp"
#include "gui_composer_scene.hpp"
#include "gui_deform_tool.hpp"
#include "gui_drag_tool.hpp"
#include "gui_file_browser.hpp"
#include "gui_geometry.hpp"
#include "gui_inspector.hpp"
#include "gui_paint_tool.hpp"
#include "gui_palette.hpp"
#include "gui_segment.hpp"
#include "gui_tool_context.hpp"
#include "undo_stack.hpp"

namespace app {

enum class ComposerMode { normal, texture };

class Composer {
 public:
  Composer(engine::Context& context, engine::Window& window, ComponentLibrary library);
  ~Composer();
  Composer(const Composer&) = delete;
  Composer& operator=(const Composer&) = delete;

  // --- actions (UI and script) ; each throws with a message on failure ----
  void new_document();
  /// File > New as the menu does it: asks first when there are unsaved changes.
  void request_new_document() { request(FilePanel::Pending::new_document); }
  /// Answers the "discard unsaved changes?" question (as its buttons do).
  void answer_discard(bool discard) { run(files_.answer_discard(discard)); }
  [[nodiscard]] bool asking_to_discard() const { return files_.asking_to_discard(); }
  void open(const std::filesystem::path& path);
  /// The file panel (gui_file_browser.hpp) as File > Open, Save as and
  /// Export bring it up: `purpose` is "open", "save" or "export"; the
  /// Collage window's "Choose..." brings it up for "collage-target".
  void ask_for_path(const std::string& purpose);
  /// The file panel while it is up (for scripts: a click on an entry), else null.
  [[nodiscard]] FileBrowser* file_browser() { return files_.browser(); }
  /// The file panel's OK: opens, saves or exports the path it names, and
  /// closes it when that worked (else says why, and stays up).
  void confirm_path();
  /// Shows a composition loaded elsewhere (from `path`) as the unmodified document.
  void open(Composition doc, const std::filesystem::path& path);
  void save(const std::filesystem::path& path);
  void export_model(const std::filesystem::path& path);
  /// Loads library component `component_id` next to the active master. Returns the new instance.
  InstanceId add_component(std::int64_t component_id);
  /// Shows below the palette where the component sits in its source model
  /// (paper Figure 6): the model's components, this one highlighted. The
  /// palette does this for the component last hovered or added.
  void preview_source(std::int64_t component_id) { palette_.preview_source(component_id); }
  /// The Collage window (gui_collage.hpp), opened.
  CollagePanel& collage_panel() { return collage_.panel(); }
  /// Starts the collage with the window's settings (on its worker thread).
  /// \throw std::runtime_error when a run is going or there is no target or element.
  void run_collage() { collage_.run(); }
  [[nodiscard]] bool collage_running() const { return collage_.running(); }
  /// A run is going or its result is not yet in the document.
  [[nodiscard]] bool collage_busy() const { return collage_.busy(); }
  /// Per frame: puts a finished run's parts into the document (one undo
  /// step, replacing the previous run's parts not kept) or reports its error.
  /// Returns true when a run ended this frame.
  bool collect_collage() { return collage_.collect(); }
  /// The instances of the last run's parts, in its order (removed ones are skipped).
  [[nodiscard]] std::vector<InstanceId> collage_parts() const { return collage_.parts(); }
  /// Keeps `id` (a part of the last run) when the collage is run again.
  void keep_collage_part(InstanceId id) { collage_.keep(id); }
  /// The paper's region control on collage part `id` (CollageTool::adjust_region). One undo step.
  void adjust_collage_region(InstanceId id, bool disregard) { collage_.adjust_region(id, disregard); }
  /// Replaces the collage part `id` by alternative `alternative` of its spot (one undo step).
  void swap_collage_part(InstanceId id, std::size_t alternative) { collage_.swap(id, alternative); }
  /// The parameter navigation: adopts the neighbour with `name` one step up (1) or down (-1). One undo step.
  void navigate_collage(const std::string& name, int direction) { collage_.navigate(name, direction); }
  /// The Segment window (gui_segment.hpp), opened: cut a model file into library components.
  SegmentPanel& segment_panel();
  /// The Segment window if it is open, else null (opens nothing).
  [[nodiscard]] SegmentPanel* open_segment_panel() { return segment_open_ ? segment_.get() : nullptr; }
  /// After components were added to the library: the palettes show them,
  /// and the source preview the model's first one.
  void library_changed(std::optional<std::int64_t> model_id = std::nullopt) { palette_.library_changed(model_id); }
  /// What the palette's find box holds (palette_filter.hpp); the pages show only matches.
  void set_palette_filter(const std::string& text) { palette_.set_filter(text); }
  void select(std::optional<InstanceId> id);
  void make_master(InstanceId id);
  void swap_with_master(InstanceId id);
  /// Snaps `id` onto its master (snap_instances), one move_with_slaves.
  void snap_to_master(InstanceId id) { drag_.snap_to_master(id); }
  /// Turns `id` (and what it carries) by `degrees` about the vertical through its centroid.
  void turn(InstanceId id, double degrees);
  /// Scales `id` (and what it carries) by `factor` about the centre of its bottom.
  void scale(InstanceId id, double factor);
  void remove(InstanceId id);
  void undo();
  void redo();
  void set_mode(ComposerMode mode) { paint_.set_texture_mode(mode == ComposerMode::texture); }
  void paint(InstanceId id, const std::string& paint_name) { paint_.paint(id, paint_name); }

  /// Starts moving the selected instance (no edit yet).
  void begin_drag();
  /// Tentative translation offset from where the drag began; snaps onto the master when close.
  void drag_to(const tools::Vec3& offset);
  /// Commits the drag (snapped pose when it snapped) as one move_with_slaves.
  void end_drag() { drag_.end(); }
  [[nodiscard]] bool dragging() const { return drag_.dragging(); }
  [[nodiscard]] bool drag_snapped() const { return drag_.snapped(); }

  /// Starts shaping a Bezier deformation of `face` of the instance's current local mesh.
  void begin_deform(InstanceId id, tools::PolygonMesh::Index face);
  /// Sets the offset (along the face normal, component units) of the selected central control points.
  void deform_to(double height) { deform_.deform_to(height); }
  /// Commits the current offsets (appending the deformation, or replacing the one this session appended).
  void commit_deform() { deform_.commit(); }
  void end_deform() { deform_.end(); }
  void set_deform_resolution(int n) { deform_.set_resolution(n); }

  /// Work a session that did not end left (autosave.hpp): offered in a
  /// dialog until recovered or declined.
  void offer_recovery(std::vector<RecoverableWork> work) { recoverable_ = std::move(work); }
  [[nodiscard]] const std::vector<RecoverableWork>& recoverable() const { return recoverable_; }
  /// Opens the newest offered work as an unsaved document (its own file,
  /// when it had one, is where Save writes) and removes its recovery file.
  void recover();
  /// Declines the offered work: its recovery files are removed.
  void decline_recovery();
  [[nodiscard]] Autosave& autosave() { return autosave_; }

  /// View > the drawing style: standard, back to front or depth darkening.
  void set_render_style(engine::RenderStyle style) { window_.render_options.style = style; }

  [[nodiscard]] const Composition& document() const { return doc_; }
  [[nodiscard]] UndoStack& undo_stack() { return *undo_; }
  [[nodiscard]] std::optional<InstanceId> selected() const { return selected_; }
  [[nodiscard]] engine::Scene& scene() { return view_.scene(); }
  [[nodiscard]] const std::optional<std::filesystem::path>& path() const { return path_; }
  tools::SnapOptions& snap_options() { return drag_.options(); }
  /// The status line: the last message, and whether it is an error.
  [[nodiscard]] const std::string& status() const { return status_; }
  [[nodiscard]] bool status_is_error() const { return status_error_; }

  /// Per frame, before rendering: rebuilds changed GPU meshes and the scene.
  void update_scene();
  /// The ImGui panels (ImGuiOverlay::build).
  void build_ui();
  /// Mouse input over the viewport (Window::on_mouse_button) and its motion (per frame).
  void mouse_button(engine::MouseButton button, bool pressed, glm::vec2 cursor, int mods);
  void mouse_moved(glm::vec2 cursor);
  void key(int key, int action, int mods);
  /// Frames the whole composition, or one instance, in the viewport between the panels.
  void frame_all() { view_.frame_all(); }
  void frame_instance(InstanceId id) { view_.frame_instance(id); }
  /// True when the window may close now (asks first when there are unsaved changes).
  bool confirm_close();

 private:
  void replace_document(Composition doc, std::optional<std::filesystem::path> path);
  void apply(const Command& command);
  void retire(std::unique_ptr<engine::GpuMesh> mesh);
  void mouse_pressed(glm::vec2 cursor, int mods);
  void carry_out(const Inspector::Edit& edit);
  void build_menu();
  void answer_recovery(bool recover_it);
  /// Where file panels start: the document's folder, else where one was last used, else here.
  [[nodiscard]] std::filesystem::path start_folder() const;
  void request(FilePanel::Pending what);
  void run(FilePanel::Pending what);
  void report(const std::string& message, bool error = false);

  engine::Context& context_;
  engine::Window& window_;
  ComponentLibrary library_;
  Composition doc_;  // one object for the composer's life: the tools hold a reference
  std::unique_ptr<UndoStack> undo_;
  std::optional<std::filesystem::path> path_;
  InstanceGeometry geometry_;
  ToolContext tools_;
  PalettePanel palette_;
  PaintTool paint_;
  DragTool drag_;
  DeformTool deform_;
  Inspector inspector_;
  FilePanel files_;
  CollageTool collage_;
  ComposerScene view_;
  std::unique_ptr<SegmentPanel> segment_;
  bool segment_open_ = false;

  std::optional<InstanceId> selected_;
  ComposerTool tool_ = ComposerTool::move;
  glm::vec2 cursor_{0.0f};
  bool close_confirmed_ = false;
  Autosave autosave_{autosave_policy_from_environment()};
  std::vector<RecoverableWork> recoverable_;
  std::string status_;
  bool status_error_ = false;
};

}  // namespace app
