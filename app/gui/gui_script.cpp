#include "gui_script.hpp"

#include "tools/atomic_file.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

double number(const ScriptLine& line, std::size_t k) {
  const std::string& w = line.words.at(k);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(w, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != w.size() || !std::isfinite(v))
    throw std::runtime_error("'" + w + "' is not a number");
  return v;
}

/// A whole number from `lo` to `hi` (a double beyond an integer type's range
/// is undefined behaviour to convert, so the range comes first).
std::int64_t whole(const ScriptLine& line, std::size_t k, double lo, double hi, const char* what) {
  const double v = number(line, k);
  if (v != std::floor(v) || v < lo || v > hi)
    throw std::runtime_error("'" + line.words[k] + "' is not " + what + " (a whole number from " +
                             std::to_string(std::int64_t(lo)) + " to " + std::to_string(std::int64_t(hi)) + ")");
  return static_cast<std::int64_t>(v);
}

// Doubles hold every whole number up to 2^53 exactly; ids and counts beyond are not typed by hand.
constexpr double kLargestWhole = 9007199254740992.0;

std::uint64_t id_at(const ScriptLine& line, std::size_t k, const Composer& composer) {
  if (line.words.size() <= k) {
    if (!composer.selected()) throw std::runtime_error("no instance given and none selected");
    return *composer.selected();
  }
  const double v = number(line, k);
  if (v < 0 || v != std::floor(v) || v > kLargestWhole) throw std::runtime_error("'" + line.words[k] + "' is not an id");
  return static_cast<std::uint64_t>(v);
}

}  // namespace

bool ScriptRunner::step(Composer& composer, engine::Window& window) {
  if (capture_) {
    if (auto image = window.take_capture()) {
      tools::write_file_atomically(*capture_, std::span<const std::uint8_t>(engine::encode_png(*image)));
      capture_.reset();
    } else {
      window.request_capture();
    }
    return true;
  }
  if (collage_waiting_) {
    // Frames go on being drawn while the worker runs; the script resumes
    // once the composer has put the result (or its error) in place.
    if (!composer.collage_running()) collage_waiting_ = false;
    else if (std::chrono::steady_clock::now() > collage_deadline_)
      throw std::runtime_error("script: the collage did not finish within 5 minutes");
    return true;
  }
  if (awaiting_) {
    if (std::filesystem::exists(*awaiting_)) {
      awaiting_.reset();
    } else if (std::chrono::steady_clock::now() > await_deadline_) {
      throw std::runtime_error("script: gave up waiting for " + awaiting_->string());
    }
    return true;
  }
  if (wait_ > 0) {
    --wait_;
    return true;
  }
  if (next_ >= lines_.size()) return false;
  const ScriptLine& line = lines_[next_++];
  const auto& w = line.words;
  const std::string& a = w[0];
  try {
    if (a == "add") composer.add_component(whole(line, 1, 0, kLargestWhole, "a component id"));
    else if (a == "preview") composer.preview_source(whole(line, 1, 0, kLargestWhole, "a component id"));
    else if (a == "find") {
      std::string text;
      for (std::size_t k = 1; k < w.size(); ++k) text += (k > 1 ? " " : "") + w[k];
      composer.set_palette_filter(text);
    }
    else if (a == "select") composer.select(id_at(line, 1, composer));
    else if (a == "drag") composer.drag_to({number(line, 1), number(line, 2), number(line, 3)});
    else if (a == "release") composer.end_drag();
    else if (a == "make-master") composer.make_master(id_at(line, 1, composer));
    else if (a == "swap") composer.swap_with_master(id_at(line, 1, composer));
    else if (a == "snap") composer.snap_to_master(id_at(line, 1, composer));
    else if (a == "remove") composer.remove(id_at(line, 1, composer));
    else if (a == "segment-open") composer.segment_panel().open(w[1]);
    else if (a == "segment-cut") {
      SegmentCut cut;
      const std::string& axis = w[1];
      if (axis != "x" && axis != "y" && axis != "z") throw std::runtime_error("segment-cut takes x, y or z first");
      cut.axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
      cut.position = static_cast<float>(number(line, 2));
      std::size_t count = w.size();
      if (count >= 5 && w[count - 2] == "tilt") {
        cut.tilt = static_cast<float>(number(line, count - 1));
        count -= 2;
      }
      if (count == 7) {
        cut.bounded = true;
        cut.centre = {static_cast<float>(number(line, 3)), static_cast<float>(number(line, 4))};
        cut.half_extent = {static_cast<float>(number(line, 5)), static_cast<float>(number(line, 6))};
      } else if (count != 3) {
        throw std::runtime_error("segment-cut AXIS POSITION [CENTRE_U CENTRE_V HALF_U HALF_V] [tilt DEGREES]");
      }
      composer.segment_panel().add_cut(cut);
    } else if (a == "segment-add") composer.library_changed(composer.segment_panel().add_to_library(w[1]));
    else if (a == "file-panel") {
      if (w[1] == "segment") (void)composer.segment_panel();
      else composer.ask_for_path(w[1]);
    } else if (a == "browse" || a == "browse-ok") {
      // The file panel if it is up, else the Segment window's model chooser.
      SegmentPanel* segment = composer.open_segment_panel();
      FileBrowser* browser = composer.file_browser();
      if (!browser && segment) browser = segment->file_browser();
      if (!browser) throw std::runtime_error("no file panel or model chooser is showing");
      if (a == "browse") browser->pick(w[1]);
      else if (composer.file_browser()) composer.confirm_path();
      else segment->open_chosen();
    }
    else if (a == "key") {
      // A key press as the window reports it (Composer::key), by name.
      static const std::map<std::string, int> kKeys = {
          {"r", GLFW_KEY_R}, {"s", GLFW_KEY_S}, {"m", GLFW_KEY_M}, {"z", GLFW_KEY_Z}, {"y", GLFW_KEY_Y},
          {"plus", GLFW_KEY_EQUAL}, {"minus", GLFW_KEY_MINUS}, {"delete", GLFW_KEY_DELETE}, {"escape", GLFW_KEY_ESCAPE}};
      const auto k = kKeys.find(w[1]);
      if (k == kKeys.end()) throw std::runtime_error("no key '" + w[1] + "' (r, s, m, z, y, plus, minus, delete, escape)");
      int mods = 0;
      if (w.size() > 2) {
        if (w[2] != "shift" && w[2] != "ctrl" && w[2] != "ctrl+shift") throw std::runtime_error("modifiers are shift, ctrl or ctrl+shift");
        if (w[2].find("shift") != std::string::npos) mods |= GLFW_MOD_SHIFT;
        if (w[2].find("ctrl") != std::string::npos) mods |= GLFW_MOD_CONTROL;
      }
      composer.key(k->second, GLFW_PRESS, mods);
    }
    else if (a == "turn") composer.turn(id_at(line, 1, composer), number(line, 2));
    else if (a == "scale") composer.scale(id_at(line, 1, composer), number(line, 2));
    else if (a == "undo") composer.undo();
    else if (a == "recover") composer.recover();
    else if (a == "collage-target") {
      CollagePanel& panel = composer.collage_panel();
      if (w[1] == "massing") {
        std::string text;
        for (std::size_t k = 2; k < w.size(); ++k) text += w[k] + " ";
        panel.set_massing(text);
        panel.set_target(CollageTargetKind::massing);
      } else if (w[1] == "composition") {
        panel.set_target(CollageTargetKind::composition);
      } else if (w[1] == "file" && w.size() == 3) {
        panel.set_target_file(w[2]);
        panel.set_target(CollageTargetKind::model_file);
      } else if (w[1] == "component" && w.size() == 3) {
        panel.set_target_component(whole(line, 2, 0, kLargestWhole, "a component id"));
        panel.set_target(CollageTargetKind::component);
      } else {
        throw std::runtime_error("collage-target massing BOXES | composition | component ID | file PATH");
      }
    } else if (a == "collage-elements") {
      CollagePanel& panel = composer.collage_panel();
      for (const std::string& label : component_labels()) panel.set_label(label, false);
      for (std::size_t k = 1; k < w.size(); ++k) panel.set_label(w[k], true);
    } else if (a == "collage-param") composer.collage_panel().set_parameter(w[1], number(line, 2));
    else if (a == "collage-run") composer.run_collage();
    else if (a == "collage-cancel") composer.collage_panel().cancel();
    else if (a == "collage-wait") {
      collage_waiting_ = true;
      collage_deadline_ = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    } else if (a == "collage-keep") composer.keep_collage_part(id_at(line, 1, composer));
    else if (a == "style") {
      const auto style = engine::parse_render_style(w[1]);
      if (!style) throw std::runtime_error("style is standard, back-to-front or depth-darkening");
      composer.set_render_style(*style);
    }
    else if (a == "collage-navigate") {
      if (w[2] != "up" && w[2] != "down") throw std::runtime_error("collage-navigate PARAMETER up|down");
      composer.navigate_collage(w[1], w[2] == "up" ? 1 : -1);
    }
    else if (a == "collage-adjust") composer.adjust_collage_region(id_at(line, 1, composer), false);
    else if (a == "collage-disregard") composer.adjust_collage_region(id_at(line, 1, composer), true);
    else if (a == "collage-swap") {
      composer.swap_collage_part(w.size() > 2 ? id_at(line, 2, composer) : id_at(line, 99, composer),
                                 static_cast<std::size_t>(whole(line, 1, 0, kLargestWhole, "a candidate number")));
    }
    else if (a == "decline-recovery") composer.decline_recovery();
    else if (a == "redo") composer.redo();
    else if (a == "mode") {
      if (w[1] != "normal" && w[1] != "texture") throw std::runtime_error("mode is 'normal' or 'texture'");
      composer.set_mode(w[1] == "texture" ? ComposerMode::texture : ComposerMode::normal);
    } else if (a == "paint") composer.paint(id_at(line, 1, composer), w[2]);
    else if (a == "deform") {
      composer.begin_deform(id_at(line, 1, composer), static_cast<tools::PolygonMesh::Index>(whole(line, 2, 0, tools::PolygonMesh::kMaxIndex - 1, "a face number")));
      if (w.size() > 4) composer.set_deform_resolution(static_cast<int>(whole(line, 4, 1, 64, "a resolution")));
      composer.deform_to(number(line, 3));
      composer.commit_deform();
    } else if (a == "auto-resize") {
      composer.snap_options().auto_resize = w[1] == "off" ? tools::AutoResize::off : tools::AutoResize::fit_inside;
    } else if (a == "save") composer.save(w[1]);
    else if (a == "open") composer.open(w[1]);
    else if (a == "export") composer.export_model(w[1]);
    else if (a == "screenshot") {
      capture_ = w[1];
      window.request_capture();
    } else if (a == "frame") {
      if (w.size() > 1) composer.frame_instance(id_at(line, 1, composer));
      else composer.frame_all();
    } else if (a == "new") {
      composer.request_new_document();
    } else if (a == "discard") {
      if (w[1] != "yes" && w[1] != "no") throw std::runtime_error("answer 'yes' or 'no'");
      if (!composer.asking_to_discard()) throw std::runtime_error("nothing asks to discard changes");
      composer.answer_discard(w[1] == "yes");
    } else if (a == "touch") {
      std::ofstream(w[1]) << "ready\n";
      if (!std::filesystem::exists(w[1])) throw std::runtime_error("cannot create " + w[1]);
    } else if (a == "await") {
      awaiting_ = w[1];
      await_deadline_ = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    }
    else if (a == "wait") wait_ = static_cast<int>(whole(line, 1, 0, 1000000, "a frame count"));
    else if (a == "quit") quit_ = true;
  } catch (const std::exception& e) {
    throw std::runtime_error("script line " + std::to_string(line.number) + " (" + a + "): " + e.what());
  }
  return true;
}

}  // namespace app
