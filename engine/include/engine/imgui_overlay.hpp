// Dear ImGui (1.86, Debian's libimgui) drawn over a Window's scene. Its Vulkan backend needs
// a VkRenderPass, so this owns one (load, not clear) plus framebuffers on the swapchain
// images, and plugs into Window::overlay.
#pragma once

#include "engine/window.hpp"

#include <functional>
#include <vector>

namespace engine {

/// \code
///   engine::ImGuiOverlay ui(context, window);
///   ui.build = [&] { ImGui::Begin("Tools"); ImGui::Text("%d faces", n); ImGui::End(); };
///   window.run(scene);
/// \endcode
/// One per process (ImGui has one global context). Takes over the window's overlay,
/// on_swapchain_recreated and mouse_captured hooks (while ImGui wants the mouse, the camera
/// ignores it). Must be destroyed before the Window.
class ImGuiOverlay {
 public:
  /// \throw std::logic_error when another ImGuiOverlay exists.
  ImGuiOverlay(const Context& context, Window& window);
  ~ImGuiOverlay();
  ImGuiOverlay(const ImGuiOverlay&) = delete;
  ImGuiOverlay& operator=(const ImGuiOverlay&) = delete;

  /// ImGui calls for one frame; run inside Window::render, between NewFrame and Render.
  std::function<void()> build;
  /// Runs each frame after the GLFW back end set ImGui's input from the
  /// window (io.MousePos, io.MouseDown, ...) and before build: where a test
  /// or a scripted session puts input of its own.
  std::function<void()> input;

 private:
  void release();  // also undoes a partial construction
  void create_framebuffers();
  void destroy_framebuffers();
  void draw(const OverlayFrame& frame);

  const Context& context_;
  Window& window_;
  VkRenderPass render_pass_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  bool backend_vulkan_ = false;
  bool backend_glfw_ = false;
};

}  // namespace engine
