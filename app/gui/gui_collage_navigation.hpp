// The paper's parameter navigation (3D Collage, Figure 4): beside the
// current collage, the collages with each of two parameters (the user's
// choice) one step down and one step up, as small offscreen renders; a click
// on one adopts its parameters. The neighbours are re-assembled from the
// run's cached matches (milliseconds each), so they are redrawn whenever the
// collage or the window's parameters change.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "collage_session.hpp"
#include "component_library.hpp"
#include "engine/engine.hpp"
#include "gui_thumbnail.hpp"
#include "thumbnail_maker.hpp"

namespace app {

/// The parameters the navigation steps, and "alpha, min-size, ..." for messages.
[[nodiscard]] const std::vector<std::string>& navigable_parameters();
[[nodiscard]] std::string navigable_names();
/// One navigation step of parameter `name` (alpha 10, max-elements 1, shares 0.05 or 0.01 for min-size).
/// \throw std::invalid_argument for a parameter it does not step.
[[nodiscard]] double parameter_step(const std::string& name);

/// What the navigation is shown of the collage (by the Collage window).
struct NavigatedCollage {
  const CollageOutcome* current = nullptr;  ///< none before a run
  std::uint64_t revision = 0;               ///< changes whenever the current collage does
  std::function<double(const std::string&)> parameter;  ///< a navigable parameter's value
  /// The collage with parameter `name` one step up (1) or down (-1); nullopt past its range.
  std::function<std::optional<CollageOutcome>(const std::string& name, int direction)> neighbour;
};

class CollageNavigator {
 public:
  /// Draws the section inside the Collage window: the two parameter
  /// choices and the views. Returns the neighbour clicked (its parameter and step).
  std::optional<std::pair<std::string, int>> build(const NavigatedCollage& collage, ComponentLibrary& library,
                                                   engine::Context& gpu);

 private:
  struct View {
    std::string parameter;
    int direction = 0;  // 0: the current collage
    std::optional<ThumbnailCells> cells;  // none: past the parameter's range
  };
  /// The views for the chosen parameters, their images kept until redrawn.
  void lay_out();
  /// Draws the next view waiting, if any: one a frame, so that a new collage
  /// (five offscreen renders) never holds up one frame.
  void redraw_next(const NavigatedCollage& collage, ComponentLibrary& library, engine::Context& gpu);
  [[nodiscard]] ThumbnailCells render(const CollageOutcome& outcome, ComponentLibrary& library, engine::Context& gpu);

  std::array<int, 2> chosen_{0, 1};  // into navigable_parameters()
  std::vector<View> views_;
  std::size_t next_redraw_ = 0;  // views_[next_redraw_...] are out of date
  // What the views show: the outcome's revision and the parameters they were stepped from.
  std::optional<std::pair<std::uint64_t, std::vector<double>>> shown_;
  std::array<int, 2> shown_choice_{-1, -1};
  std::unique_ptr<ThumbnailMaker> maker_;
  std::map<std::int64_t, tools::PolygonMesh> meshes_;  // library components, by id
};

}  // namespace app
