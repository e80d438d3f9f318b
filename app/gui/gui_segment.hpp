// The composer's Segment window (paper section 3.2, Figure 4): open a model
// file, place cut planes on it (size-adjustable ones included), see the
// pieces it would make coloured by the label each would get, and add the
// model with its components to the library, as `library add` does.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "component_library.hpp"
#include "engine/context.hpp"
#include "gui_file_browser.hpp"
#include "gui_thumbnail.hpp"
#include "library_ingest.hpp"
#include "render_bridge.hpp"
#include "thumbnail_maker.hpp"

namespace app {

/// One cut as the window edits it, relative to the model's bounding box so
/// that the same numbers make sense for a model of any size or unit.
struct SegmentCut {
  int axis = 1;             ///< the plane's normal: 0 x, 1 y (a horizontal cut), 2 z
  float position = 0.5f;    ///< along that axis, 0 at the box's low side, 1 at its high side
  bool bounded = false;     ///< a rectangle rather than the whole plane
  /// The rectangle's centre and half extents, as fractions of the box's
  /// extents along the other two axes (in x, y, z order: for a horizontal
  /// cut, x then z).
  std::array<float, 2> centre{0.5f, 0.5f};
  std::array<float, 2> half_extent{0.25f, 0.25f};
  /// Degrees the plane leans from square across the axis, turned about the
  /// first of the other two (x for a horizontal cut, y for upright ones):
  /// a cut along a roof's slope, or a bevelled one.
  float tilt = 0.0f;
};

class SegmentPanel {
 public:
  /// The model chooser starts in `folder`.
  SegmentPanel(engine::Context& context, ComponentLibrary& library, const std::filesystem::path& folder);

  /// Reads a model to segment (replacing any open one).
  /// \throw as read_model_file_for_library.
  void open(const std::filesystem::path& path);
  [[nodiscard]] bool has_model() const { return model_.has_value(); }
  void add_cut(const SegmentCut& cut);
  [[nodiscard]] const std::vector<SegmentCut>& cuts() const { return cuts_; }
  /// The cuts as planes in the model file's units (what `library add --cut` takes).
  [[nodiscard]] std::vector<tools::CutPlane> planes() const;
  /// Segments the model by the cuts and adds it with its components to the
  /// library (one transaction). Returns the new model's id.
  /// \throw std::runtime_error when there is no model, or as ingest and the library.
  std::int64_t add_to_library(const std::string& name);

  /// The model chooser while the window shows it (until a model is open,
  /// and again after "Choose another model"), else null.
  [[nodiscard]] FileBrowser* file_browser() { return choosing_ ? &browser_ : nullptr; }
  /// The chooser's Open: reads the model it names; a failure is said in the window.
  void open_chosen();

  /// The ImGui window. Returns the model id when its button added one.
  std::optional<std::int64_t> build(bool* open);

 private:
  void update_preview();

  engine::Context& context_;
  ComponentLibrary& library_;
  std::optional<ModelFileForLibrary> model_;
  std::filesystem::path path_;
  tools::ModelUnits units_;
  std::vector<SegmentCut> cuts_;
  FileBrowser browser_;
  bool choosing_ = true;
  std::array<char, 128> name_buffer_{};
  bool preview_dirty_ = true;
  std::optional<ThumbnailCells> preview_;
  std::string preview_summary_;  // "2 pieces: bottom, top" or why there are none
  std::string message_;
  bool message_error_ = false;
  std::unique_ptr<ThumbnailMaker> preview_maker_;
};

}  // namespace app
