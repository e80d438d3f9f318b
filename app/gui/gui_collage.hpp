// The composer's Collage window (3D Collage, Gal et al., sections 4 and 6):
// choose a target (the composition on screen, a library component, a
// massing typed in metres, or a model file read on the worker thread) and
// the elements (by label), set the
// parameters, and Run: the collage is computed on a worker thread, with a
// progress bar and Cancel, while the window keeps drawing; the result comes
// back as instances of library components, in one undo step, replacing the
// previous run's parts that were not kept. A placed part's other candidates
// can be swapped in, and the collages with a parameter stepped down or up
// (gui_collage_navigation.hpp) adopted.
//
// The panel owns the run (its thread and its CollageSession); the composer
// owns the document and applies what the panel hands back.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "collage_session.hpp"
#include "component_library.hpp"
#include "gui_tool_context.hpp"
#include "gui_collage_navigation.hpp"
#include "massing.hpp"

namespace app {

enum class CollageTargetKind { composition, component, massing, model_file };

/// Sets a parameter of `request` by name: alpha, min-size, visibility,
/// overlap, coverage, max-elements, upright (0/1), finish (0/1).
/// \throw std::invalid_argument for an unknown name or a value out of range.
void set_collage_parameter(CollageRequest& request, const std::string& name, double value);

class CollagePanel {
 public:
  explicit CollagePanel(std::filesystem::path library_path);
  /// Cancels a run in progress and waits for its thread.
  ~CollagePanel();
  CollagePanel(const CollagePanel&) = delete;
  CollagePanel& operator=(const CollagePanel&) = delete;

  // --- settings (the window's controls, and the script's) ------------------
  void set_target(CollageTargetKind kind) { target_kind_ = kind; }
  [[nodiscard]] CollageTargetKind target_kind() const { return target_kind_; }
  void set_target_component(std::int64_t id) { target_component_ = id; }
  /// A model file (any format the importer reads), scaled to metres as
  /// `library add` does; it is read on the worker thread when the run starts.
  void set_target_file(std::filesystem::path path) { target_file_ = std::move(path); }
  [[nodiscard]] const std::filesystem::path& target_file() const { return target_file_; }
  /// \throw std::invalid_argument as parse_massing.
  void set_massing(const std::string& text);
  /// Which labels' components are the elements.
  void set_label(const std::string& label, bool on);
  /// Sets a parameter by name: alpha, min-size, visibility, overlap, coverage, max-elements, upright (0/1), finish (0/1).
  /// \throw std::invalid_argument for an unknown name or a value out of range.
  void set_parameter(const std::string& name, double value);
  [[nodiscard]] const CollageRequest& request() const { return request_; }
  /// A parameter the navigation steps (navigable_names), by name. \throw std::invalid_argument for another.
  [[nodiscard]] double parameter(const std::string& name) const;
  /// The assembly parameters with `name` one step (parameter_step) up
  /// (`direction` 1) or down (-1); nullopt when that leaves its range.
  [[nodiscard]] std::optional<tools::AssemblyParams> stepped(const std::string& name, int direction) const;
  /// The paper's parameter navigation (Figure 4): steps `name` and
  /// re-assembles the last run's matches with it (fast: no matching).
  /// \throw std::logic_error while running or before a run; std::invalid_argument past the range.
  CollageOutcome navigate(const std::string& name, int direction);
  /// The last run's matches assembled with `params`, the run left as it is (a neighbour's view).
  [[nodiscard]] CollageOutcome neighbour(const tools::AssemblyParams& params);
  /// Counts changes of the last outcome (a run, swap, region edit or step), so views of it know when to redraw.
  [[nodiscard]] std::uint64_t outcome_revision() const { return outcome_revision_; }

  // --- running ----------------------------------------------------------------
  /// Starts a run on the worker thread. `composition_mesh` is the document's
  /// parts in place (for the composition target), `elements` the library
  /// components by label. \throw std::runtime_error when a run is going or
  /// the target is empty.
  void run(tools::PolygonMesh composition_mesh, ComponentLibrary& library);
  void cancel();
  [[nodiscard]] bool running() const { return worker_.joinable() && !finished_; }
  /// Running, or ended with its result not yet taken.
  [[nodiscard]] bool busy() const { return worker_.joinable(); }
  /// The stage and its done fraction, while running.
  [[nodiscard]] std::pair<std::string, double> progress() const;
  /// Once, when a run has ended: its outcome, or the error that ended it (a
  /// cancelled run gives "cancelled").
  struct Finished {
    std::optional<CollageOutcome> outcome;
    std::string error;
    std::optional<tools::PolygonMesh> target;  ///< a model file's target, as read (shown as the ghost)
  };
  [[nodiscard]] std::optional<Finished> take_finished();
  /// The outcome with part `part` replaced by its alternative `alternative`
  /// (fast: no matching). \throw std::out_of_range, std::logic_error.
  [[nodiscard]] CollageOutcome swap(std::size_t part, std::size_t alternative);
  /// The region around parts `region` assembled again with the window's
  /// parameters and elements (see CollageSession::adjust_region); fast (no
  /// matching), so it runs on the calling thread.
  [[nodiscard]] CollageOutcome adjust_region(const std::vector<std::size_t>& region, const std::vector<std::size_t>& keep,
                                             const std::vector<std::size_t>& disregard, ComponentLibrary& library);
  [[nodiscard]] const std::optional<CollageOutcome>& last_outcome() const { return last_; }
  /// The last run's target, while the window shows it as a ghost (its "show target" box).
  [[nodiscard]] const tools::PolygonMesh* ghost() const { return show_ghost_ && ghost_ ? &*ghost_ : nullptr; }
  void show_ghost(bool on) { show_ghost_ = on; }

  /// The ImGui window. `selected_part` is the index in the last outcome of
  /// the part selected in the view, if it is one; returns what the user asked for.
  struct Asked {
    bool run = false;
    std::optional<std::size_t> swap_alternative;  ///< for the selected part
    bool keep = false, disregard = false, adjust = false;  ///< for the selected part
    bool choose_model_file = false;  ///< the file panel, for the target
    std::optional<std::pair<std::string, int>> navigate;  ///< a neighbour clicked: its parameter and step
  };
  Asked build(bool* open, std::optional<std::size_t> selected_part, ComponentLibrary& library, engine::Context& gpu);

 private:
  void join();

  std::filesystem::path library_path_;
  CollageTargetKind target_kind_ = CollageTargetKind::massing;
  std::int64_t target_component_ = 0;
  std::filesystem::path target_file_;
  std::vector<MassingBox> massing_;
  std::array<char, 256> massing_text_{};
  std::map<std::string, bool> labels_{{"top", true}, {"central", true}, {"bottom", true}, {"side", true}};
  CollageRequest request_;

  std::unique_ptr<CollageSession> session_;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  std::atomic<bool> finished_{false};
  mutable std::mutex mutex_;  // guards stage_, fraction_, result_
  std::string stage_;
  double fraction_ = 0.0;
  std::optional<Finished> result_;
  std::optional<CollageOutcome> last_;
  std::optional<tools::PolygonMesh> ghost_;
  bool show_ghost_ = true;
  std::string message_;
  std::uint64_t outcome_revision_ = 0;
  CollageNavigator navigator_;
};

/// The Collage window in the composer: the panel (made on first use) and
/// which parts of the document its runs placed — the last run's result in
/// its order, parts kept from earlier runs, the ones marked to keep — so a
/// run replaces exactly the parts not kept, and a region edit or a swap
/// finds the part's spot in the result.
class CollageTool {
 public:
  explicit CollageTool(ToolContext& tools) : tools_(tools) {}

  /// The window, opened.
  CollagePanel& panel();
  [[nodiscard]] bool running() const { return panel_ && panel_->running(); }
  [[nodiscard]] bool busy() const { return panel_ && panel_->busy(); }
  /// Starts a run with the window's settings; the composition as target is
  /// what is on screen less the last run's parts not kept.
  /// \throw std::runtime_error when a run is going or there is no target or element.
  void run();
  /// Per frame: puts a finished run's parts into the document (one undo
  /// step) or reports its error. Returns true when a run ended this frame.
  bool collect();
  /// The instances of the runs' parts still in the document: the last run's, in its order, then kept earlier ones.
  [[nodiscard]] std::vector<InstanceId> parts() const;
  /// Keeps `id` (a part of a run) when the collage is run again.
  void keep(InstanceId id);
  /// The paper's region control: "adjust" assembles the target part `id`
  /// covers again, "disregard" removes it and assembles its region without it.
  void adjust_region(InstanceId id, bool disregard);
  /// Steps parameter `name` up (1) or down (-1) and puts the collage it
  /// gives in place of the run's parts not kept (one undo step).
  void navigate(const std::string& name, int direction);
  /// Replaces part `id` by alternative `alternative` of its spot (one undo step).
  void swap(InstanceId id, std::size_t alternative);
  /// The window, when open; what its buttons ask for the selected part is
  /// done after it is drawn. Returns true when it asks for the file panel
  /// to choose a model file as the target (the composer's, purpose "collage-target").
  bool build(std::optional<InstanceId> selected);
  /// The target as a ghost: its polygons' edges (a large target, its box); extends `all` by it.
  void add_ghost(engine::Scene& scene, tools::Aabb& all) const;

 private:
  /// Puts an outcome's parts in the document: a run's replace the last
  /// run's parts not kept; a region edit's (`whole`) replace all of them.
  void apply(const CollageOutcome& outcome, bool whole = false, const std::string& name = {});
  [[nodiscard]] std::optional<std::size_t> part_index(InstanceId id) const;

  ToolContext& tools_;
  std::unique_ptr<CollagePanel> panel_;
  bool open_ = false;
  std::vector<InstanceId> parts_;    // the parts of the collage session's result, in its order
  std::vector<InstanceId> earlier_;  // parts kept from runs before it (not in that result)
  std::set<InstanceId> kept_;
};

}  // namespace app
