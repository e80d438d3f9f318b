// Scripted sessions of the composer (archcollage gui --script FILE): one
// action per line, run one per frame through the same Composer actions the
// mouse and panels use, so tests and screenshots exercise the real paths.
//
//   add COMPONENT_ID          select INSTANCE_ID       drag DX DY DZ
//   release                   make-master ID           swap [ID]
//   snap [ID]                 remove [ID]              undo / redo
//   mode normal|texture       paint ID PAINT           deform ID FACE HEIGHT
//   auto-resize on|off        save PATH                open PATH
//   export PATH               screenshot PATH          frame [ID]
//   wait FRAMES               quit
//   touch FILE                await FILE
//   new                       discard yes|no   (answers "discard unsaved changes?")
//   preview COMPONENT_ID      (shows the component in its source model below the palette)
//   find [WORDS...]           (types into the palette's find box; none clears it)
//   turn ID DEGREES           (about the vertical through its centroid, as the Turn buttons)
//   scale ID FACTOR           (about the centre of its bottom, as the Size buttons)
//   segment-open MODEL        (File > Segment a model: opens the window on a model file)
//   segment-cut x|y|z POSITION [CENTRE_U CENTRE_V HALF_U HALF_V] [tilt DEGREES]
//                             (a cut across that axis at 0..1 of the model's extent;
//                             bounded with the rectangle's centre and half size as
//                             fractions of the other two extents, in x, y, z order;
//                             tilted about the first other axis by DEGREES)
//   segment-add NAME          (segments by the cuts and adds the model to the library)
//   file-panel open|save|export|collage-target|segment
//                             (File > Open, Save as, Export, Segment: the file panel or
//                             the Segment window's model chooser, as the menu shows them)
//   browse NAME               (a click on an entry of the panel's listing: "..", a folder, a file)
//   browse-ok                 (the panel's OK, or the chooser's Open)
//   key r|s|m|z|y|plus|minus|delete|escape [shift|ctrl|ctrl+shift]
//                             (a key press, as the window passes it on)
//   recover / decline-recovery (answers "recover unsaved work?" after a crash)
//   collage-target massing W x D x H [at X,Z] [; ...] | composition | component ID | file PATH (a model file)
//   collage-elements LABEL...  (the labels whose components are the elements)
//   collage-param NAME VALUE   (alpha, min-size, visibility, overlap, coverage, max-elements, upright, finish)
//   collage-run / collage-cancel / collage-wait (until the run's parts are in the document)
//   collage-keep [ID]          collage-swap ALTERNATIVE [ID]  (a part of the last run)
//   collage-adjust [ID]        collage-disregard [ID]  (its region assembled again; without it)
//   collage-navigate PARAM up|down (adopt the neighbour: PARAM one step up or down, re-assembled)
//   style standard|back-to-front|depth-darkening      (View > the drawing style)
//
// touch and await let an outside driver take turns with the script (a test
// moving the real mouse with xdotool): touch creates FILE, await pauses the
// script until FILE exists (giving up after a minute).
// Blank lines and lines starting with '#' are ignored. IDs without a value
// default to the selected instance.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/engine.hpp"
#include "gui_composer.hpp"
#include "gui_script_reader.hpp"

namespace app {

class ScriptRunner {
 public:
  explicit ScriptRunner(std::vector<ScriptLine> lines) : lines_(std::move(lines)) {}
  /// Runs the next action (or waits for a capture). Returns false when the script is over.
  /// \throw std::runtime_error naming the line when an action fails.
  bool step(Composer& composer, engine::Window& window);
  [[nodiscard]] bool finished() const {
    return next_ >= lines_.size() && !capture_ && !awaiting_ && !collage_waiting_ && wait_ == 0;
  }
  [[nodiscard]] bool quit_requested() const { return quit_; }

 private:
  std::vector<ScriptLine> lines_;
  std::size_t next_ = 0;
  int wait_ = 0;
  std::optional<std::filesystem::path> capture_;
  bool quit_ = false;
  std::optional<std::filesystem::path> awaiting_;
  std::chrono::steady_clock::time_point await_deadline_;
  bool collage_waiting_ = false;  // collage-wait: until the run is over and its parts are in
  std::chrono::steady_clock::time_point collage_deadline_;
};

}  // namespace app
