// What the composer hands each of its tools (gui_composer.hpp): the GPU and
// the window to draw with, the library, the document to read, and the two
// ways to act on it — an edit as one undo step, and a message in the status
// line. The tools own their own state; the composer owns the document, the
// undo stack and the frame loop.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <glm/vec2.hpp>

#include "component_library.hpp"
#include "composition.hpp"
#include "engine/engine.hpp"
#include "paints.hpp"
#include "undo_stack.hpp"

namespace app {

class InstanceGeometry;

struct ToolContext {
  engine::Context& gpu;
  engine::Window& window;
  ComponentLibrary& library;
  /// The open document: one object for the composer's whole life (opening a
  /// file replaces what it holds), so a reference stays good.
  Composition& doc;
  /// Each instance's meshes for drawing, picking and snapping (gui_geometry.hpp).
  InstanceGeometry& geometry;
  /// Applies `command` as one undo step and says so in the status line.
  std::function<void(const Command& command)> apply;
  /// A message in the status line (an error is also written to stderr).
  std::function<void(const std::string& message, bool error)> report;
  /// The paint an instance is drawn in now (the paint tool's say), or null for its source colours.
  std::function<const Paint*(const Instance& instance)> shown_paint;
  /// Hands a GPU mesh that was replaced to the deletion queue: it may still
  /// be in use by a frame in flight.
  std::function<void(std::unique_ptr<engine::GpuMesh> mesh)> retire;
  /// Frames the whole composition at the next frame (after parts were placed).
  std::function<void()> reframe;

  /// The window's size in screen coordinates (what the cursor is measured in).
  [[nodiscard]] glm::vec2 viewport() const;
};

}  // namespace app
