// The interactive composer (paper section 3.3): palettes, placing and
// snapping components, texture mode and face deformation, in one window.
//
// Every edit goes through the UndoStack as a Command. Interaction state that
// is not yet an edit (a drag in progress, a deformation being shaped) lives
// here and is drawn as an override of the document, then committed as ONE
// command on release, so undo steps match what the user did.
//
// The same actions drive the mouse/ImGui interface and the --script lines,
// so a scripted test exercises the code paths a user does.
#pragma once

#include <filesystem>
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "autosave.hpp"
#include "component_library.hpp"
#include "composition.hpp"
#include "engine/engine.hpp"
#include "gui_collage.hpp"
#include "gui_file_browser.hpp"
#include "gui_segment.hpp"
#include "gui_thumbnail.hpp"
#include "paints.hpp"
#include "render_bridge.hpp"
#include "thumbnail_maker.hpp"
#include "tools/attachable_face.hpp"
#include "tools/bezier_patch.hpp"
#include "tools/snap_faces.hpp"
#include "undo_stack.hpp"

namespace app {

enum class ComposerMode { normal, texture };
enum class ComposerTool { move, deform };

class Composer {
 public:
  Composer(engine::Context& context, engine::Window& window, ComponentLibrary library);
  ~Composer();
  Composer(const Composer&) = delete;
  Composer& operator=(const Composer&) = delete;

  // --- actions (UI and script) ; each throws with a message on failure ----
  void new_document();
  /// File > New as the menu does it: asks first when there are unsaved changes.
  void request_new_document();
  /// Answers the "discard unsaved changes?" question (as its buttons do).
  void answer_discard(bool discard);
  [[nodiscard]] bool asking_to_discard() const { return pending_ != Pending::none; }
  void open(const std::filesystem::path& path);
  /// The file panel (gui_file_browser.hpp) as File > Open, Save as and
  /// Export bring it up: `purpose` is "open", "save" or "export".
  void ask_for_path(const std::string& purpose);
  /// The file panel while it is up (for scripts: a click on an entry), else null.
  [[nodiscard]] FileBrowser* file_browser() { return path_purpose_.empty() ? nullptr : &file_browser_; }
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
  void preview_source(std::int64_t component_id) { previewed_ = component_id; }
  /// The Collage window (gui_collage.hpp), opened.
  CollagePanel& collage_panel();
  /// Starts the collage with the window's settings (on its worker thread).
  /// \throw std::runtime_error when a run is going or there is no target or element.
  void run_collage();
  [[nodiscard]] bool collage_running() const { return collage_ && collage_->running(); }
  /// Per frame: puts a finished run's parts into the document (one undo
  /// step, replacing the previous run's parts not kept) or reports its error.
  /// Returns true when a run ended this frame.
  bool collect_collage();
  /// The instances of the last run's parts, in its order (removed ones are skipped).
  [[nodiscard]] std::vector<InstanceId> collage_parts() const;
  /// Keeps `id` (a part of the last run) when the collage is run again.
  void keep_collage_part(InstanceId id);
  /// The paper's region control on collage part `id`: "adjust" assembles
  /// the target it covers again (the window's parameters and labels),
  /// "disregard" removes it and assembles its region without it; kept parts
  /// stay. One undo step.
  void adjust_collage_region(InstanceId id, bool disregard);
  /// Replaces the collage part `id` by alternative `alternative` of its spot (one undo step).
  void swap_collage_part(InstanceId id, std::size_t alternative);
  /// The Segment window (gui_segment.hpp), opened: cut a model file into library components.
  SegmentPanel& segment_panel();
  /// The Segment window if it is open, else null (opens nothing).
  [[nodiscard]] SegmentPanel* open_segment_panel() { return segment_open_ ? segment_.get() : nullptr; }
  /// After components were added to the library: the palettes show them,
  /// and the source preview the model's first one.
  void library_changed(std::optional<std::int64_t> model_id = std::nullopt);
  /// What the palette's find box holds (palette_filter.hpp); the pages show only matches.
  void set_palette_filter(const std::string& text);
  void select(std::optional<InstanceId> id);
  void make_master(InstanceId id);
  void swap_with_master(InstanceId id);
  /// Snaps `id` onto its master (snap_instances), one move_with_slaves.
  void snap_to_master(InstanceId id);
  /// Turns `id` (and what it carries) by `degrees` about the vertical through its centroid.
  void turn(InstanceId id, double degrees);
  /// Scales `id` (and what it carries) by `factor` about the centre of its bottom.
  void scale(InstanceId id, double factor);
  void remove(InstanceId id);
  void undo();
  void redo();
  void set_mode(ComposerMode mode) { mode_ = mode; }
  void paint(InstanceId id, const std::string& paint_name);

  /// Starts moving the selected instance (no edit yet).
  void begin_drag();
  /// Tentative translation offset from where the drag began; snaps onto the master when close.
  void drag_to(const tools::Vec3& offset);
  /// Commits the drag (snapped pose when it snapped) as one move_with_slaves.
  void end_drag();
  [[nodiscard]] bool dragging() const { return drag_.has_value(); }
  [[nodiscard]] bool drag_snapped() const { return drag_ && drag_->snap.has_value(); }

  /// Starts shaping a Bezier deformation of `face` of the instance's current local mesh.
  void begin_deform(InstanceId id, tools::PolygonMesh::Index face);
  /// Sets the offset (along the face normal, component units) of the selected central control points.
  void deform_to(double height);
  /// Commits the current offsets (appending the deformation, or replacing the one this session appended).
  void commit_deform();
  void end_deform();
  void set_deform_resolution(int n);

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

  [[nodiscard]] const Composition& document() const { return *doc_; }
  [[nodiscard]] UndoStack& undo_stack() { return *undo_; }
  [[nodiscard]] std::optional<InstanceId> selected() const { return selected_; }
  [[nodiscard]] engine::Scene& scene() { return scene_; }
  [[nodiscard]] const std::optional<std::filesystem::path>& path() const { return path_; }
  tools::SnapOptions& snap_options() { return snap_options_; }

  /// Per frame, before rendering: rebuilds changed GPU meshes and the scene.
  void update_scene();
  /// The ImGui panels (ImGuiOverlay::build).
  void build_ui();
  /// Mouse input over the viewport (Window::on_mouse_button) and its motion (per frame).
  void mouse_button(engine::MouseButton button, bool pressed, glm::vec2 cursor, int mods);
  void mouse_moved(glm::vec2 cursor);
  void key(int key, int action, int mods);
  /// Frames the whole composition, or one instance, in the viewport between the panels.
  void frame_all();
  void frame_instance(InstanceId id);
  /// True when the window may close now (asks first when there are unsaved changes).
  bool confirm_close();

 private:
  /// Where the instance is drawn now: during a drag, the dragged one at its
  /// tentative (or snapped) pose and its slaves carried along with it.
  [[nodiscard]] tools::Transform shown_pose(const Instance& inst) const;
  struct Geometry;  // per instance: local mesh, snap component (BVH), GPU batches
  struct Drag {
    InstanceId id;
    tools::Transform start;
    tools::Transform tentative;
    std::optional<tools::DragSnap> snap;
    // mouse dragging: plane through the grab point
    bool by_mouse = false;
    bool vertical = false;
    tools::Vec3 grab_point{0.0};
    tools::Vec3 plane_normal{0.0, 1.0, 0.0};
    std::vector<InstanceId> followers;  // its slaves, all the way down: they move with it
  };
  struct Deform {
    InstanceId id;
    tools::PolygonMesh base;  // the instance's local mesh before this deformation
    tools::BezierDeformation deformation;
    std::unique_ptr<tools::PreparedBezierDeformation> prepared;
    tools::Vec3 normal{0.0};  // seed face normal, local frame
    double scale = 1.0;       // component units per pixel of vertical mouse motion
    std::array<bool, 4> picked{true, true, true, true};  // central points moved together
    double height = 0.0;
    std::optional<std::size_t> committed_index;  // where this session's deformation sits
    std::unique_ptr<engine::GpuMesh> preview;
    const engine::Texture* preview_texture = nullptr;  // the part's paint, if it is shown painted
    bool dragging = false;
    float drag_start_y = 0.0f;
    double drag_start_height = 0.0;
  };
  enum class Pending { none, new_document, open, close };

  Geometry& geometry(InstanceId id);
  /// The paint the instance is drawn in now: its own, cement in texture mode when it has none, else none.
  [[nodiscard]] const Paint* shown_paint(const Instance& inst) const;
  void drop_stale_geometry();
  [[nodiscard]] tools::Aabb world_box(InstanceId id);
  [[nodiscard]] std::optional<std::pair<InstanceId, tools::RayHit>> pick(glm::vec2 cursor);
  [[nodiscard]] glm::vec2 viewport() const;
  void frame(const engine::Bounds& bounds);
  void replace_document(std::unique_ptr<Composition> doc, std::optional<std::filesystem::path> path);
  void update_deform_preview();
  void apply(const Command& command);
  void retire(std::unique_ptr<engine::GpuMesh> mesh);
  void retire(Geometry& g);
  void release_retired();
  void drop_deform();
  void build_menu();
  void build_palette();
  const ThumbnailCells* thumbnail(const ComponentSummary& c);
  void build_inspector();
  void build_popups();
  /// Where file panels start: the document's folder, else where one was last used, else here.
  [[nodiscard]] std::filesystem::path start_folder() const;
  void request(Pending what);
  void run_pending();
  void report(const std::string& message, bool error = false);

  engine::Context& context_;
  engine::Window& window_;
  ComponentLibrary library_;
  std::unique_ptr<Composition> doc_;
  std::unique_ptr<UndoStack> undo_;
  std::optional<std::filesystem::path> path_;
  std::map<InstanceId, std::unique_ptr<Geometry>> geometry_;
  std::vector<std::unique_ptr<engine::GpuMesh>> retired_;  // freed when the next frame begins
  // The components' own texture files by path, loaded on first use and kept
  // (never changed, so never retired); null where a file cannot be read.
  std::map<std::string, std::unique_ptr<engine::Texture>> source_textures_;
  const engine::Texture* source_texture(const ComponentAsset& asset, const std::string& path);
  // Texture mode's paints, uploaded (with mipmaps: they tile many times) on first use.
  std::map<std::string, std::unique_ptr<engine::Texture>> paint_textures_;
  const engine::Texture& paint_texture(const Paint& paint);
  std::map<std::string, ThumbnailCells> paint_swatches_;  // the palette's samples of each paint
  const ThumbnailCells& paint_swatch(const Paint& paint);
  engine::Scene scene_;
  std::optional<InstanceId> selected_;
  std::optional<Drag> drag_;
  std::optional<Deform> deform_;
  ComposerMode mode_ = ComposerMode::normal;
  ComposerTool tool_ = ComposerTool::move;
  std::string current_paint_ = "cement";
  tools::SnapOptions snap_options_;
  glm::vec2 cursor_{0.0f};
  bool framed_once_ = false;

  // palette
  std::map<std::string, std::vector<ComponentSummary>> palette_;
  std::map<std::string, int> palette_page_;
  std::array<char, 64> palette_filter_{};  // the find box, as ImGui edits it
  std::map<std::int64_t, std::optional<ThumbnailCells>> thumbnails_;  // decoded on first show
  std::optional<std::int64_t> previewed_;  // the component whose source model the palette shows
  struct SourcePreview {
    std::string model_name;
    std::optional<ThumbnailCells> cells;  // none when it could not be drawn
  };
  std::map<std::int64_t, std::optional<SourcePreview>> source_previews_;  // made on first show; none: not in the library
  std::unique_ptr<ThumbnailMaker> preview_maker_;
  const SourcePreview* source_preview(std::int64_t component_id);

  std::unique_ptr<SegmentPanel> segment_;
  bool segment_open_ = false;
  std::unique_ptr<CollagePanel> collage_;
  bool collage_open_ = false;
  std::vector<InstanceId> collage_parts_;  // the parts of the collage session's result, in its order
  std::vector<InstanceId> collage_earlier_;  // parts kept from runs before it (not in that result)
  std::set<InstanceId> collage_kept_;
  /// Puts an outcome's parts in the document: a run's replace the last
  /// run's parts not kept; a region edit's (`whole`) replace all of them.
  void apply_collage(const CollageOutcome& outcome, bool whole = false, const std::string& name = {});
  [[nodiscard]] std::optional<std::size_t> collage_part_index(InstanceId id) const;

  // file dialogs and messages
  Pending pending_ = Pending::none;
  bool ask_discard_ = false;
  bool close_discard_popup_ = false;
  bool ask_path_ = false;         // open the file panel at the next frame
  bool close_path_popup_ = false;  // the file panel's choice was carried out
  std::string path_purpose_;       // "open", "save", "export"; empty while no file panel is up
  FileBrowser file_browser_;
  std::optional<std::filesystem::path> last_folder_;  // where the file panel was last used
  bool close_confirmed_ = false;
  Autosave autosave_{autosave_policy_from_environment()};
  std::vector<RecoverableWork> recoverable_;
  std::string status_;
  bool status_error_ = false;
};

}  // namespace app
