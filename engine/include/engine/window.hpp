// A GLFW window with a swapchain: the interactive render target. Survives resizing and
// minimising; mouse input drives the window's camera (see CameraController).
#pragma once

#include "engine/buffer.hpp"
#include "engine/deletion_queue.hpp"
#include "engine/image.hpp"
#include "engine/png.hpp"
#include "engine/render_target.hpp"
#include "engine/renderer.hpp"
#include "engine/swapchain.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>

struct GLFWwindow;

namespace engine {

struct WindowCreateInfo {
  std::string title = "archcollage";
  int width = 1280;  ///< screen coordinates
  int height = 720;
  bool vsync = true;
  VkSampleCountFlagBits max_samples = VK_SAMPLE_COUNT_4_BIT;
  bool visible = true;
};

/// What an overlay (e.g. Dear ImGui) gets to draw on top of the scene. The swapchain image
/// is in COLOR_ATTACHMENT_OPTIMAL and must be left so; the scene pass has ended, so the
/// overlay may begin its own VkRenderPass (loadOp LOAD, initial and final layout
/// COLOR_ATTACHMENT_OPTIMAL) on a framebuffer made from `view`, or use dynamic rendering.
struct OverlayFrame {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  uint32_t image_index = 0;  ///< index into Window::swapchain().views()
  VkExtent2D extent{};
  VkFormat format = VK_FORMAT_UNDEFINED;
};

/// \code
///   engine::Context context({.enable_presentation = true});
///   engine::Window window(context, {.title = "viewer"});
///   window.camera().frame(scene.bounds(), window.aspect());
///   window.run(scene);  // until the window is closed
/// \endcode
class Window final : public RenderTarget {
 public:
  /// \throw std::invalid_argument when `context` was created without enable_presentation.
  /// \throw std::runtime_error when GLFW cannot create the window or its surface.
  Window(const Context& context, const WindowCreateInfo& info = {});
  ~Window() override;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Swapchain size in pixels; 0x0 while minimised.
  VkExtent2D extent() const override;
  /// Acquires, draws and presents one frame (recreating the swapchain when it is out of
  /// date or the framebuffer changed size). Returns false, drawing nothing, while minimised
  /// or when the swapchain had to be recreated first.
  bool render(const Scene& scene, const Camera& camera) override;
  /// Draws with the window's own camera.
  bool render(const Scene& scene) { return render(scene, camera_); }

  bool should_close() const;
  void request_close();
  void poll_events();
  /// Blocks until an event arrives (used while minimised); `timeout_s` < 0 waits forever.
  void wait_events(double timeout_s = -1.0);
  /// Main loop: poll input, call `per_frame` (may edit the scene), draw; waits for events
  /// while minimised. Keys: F frames the scene, 0 iso, 1 front, 2 back, 3 right, 4 left, 5 top.
  void run(Scene& scene, const std::function<void(Window&)>& per_frame = {});

  /// How frames are drawn (the collage styles of render_style.hpp); read each frame.
  RenderOptions render_options;

  Camera& camera() { return camera_; }
  CameraController& controller() { return controller_; }
  GLFWwindow* glfw_window() const { return window_; }
  const Swapchain& swapchain() const { return *swapchain_; }
  VkSampleCountFlagBits samples() const { return renderer_->samples(); }

  /// Overlay pass after the scene, before present (the place for Dear ImGui).
  std::function<void(const OverlayFrame&)> overlay;
  /// Called after the swapchain was (re)created, e.g. to rebuild overlay framebuffers.
  std::function<void(const Window&)> on_swapchain_recreated;
  /// When it returns true the camera ignores the mouse (e.g. ImGui::GetIO().WantCaptureMouse).
  std::function<bool()> mouse_captured;
  /// When it returns true the window's own keys (F, 0-5) are left alone
  /// (e.g. ImGui::GetIO().WantCaptureKeyboard while a text field is typed in).
  std::function<bool()> keyboard_captured;
  /// Mouse buttons and keys, after the camera controls saw them (GLFW action/mods values).
  std::function<void(MouseButton, bool pressed, glm::vec2 cursor, int mods)> on_mouse_button;
  std::function<void(int key, int action, int mods)> on_key;

  /// Copies the next rendered frame to the CPU; read it with take_capture() after render().
  void request_capture();
  /// The captured frame (RGBA8), or nullopt when none was captured since the last call.
  std::optional<RgbaImage> take_capture();

  /// Destroys `object` once no frame in flight can use it: after the fence
  /// of the newest frame begun so far (the one being recorded, if any) has
  /// signalled. For GPU objects replaced while frames are in flight.
  template <typename T>
  void retire(std::unique_ptr<T> object) {
    retired_.retire(std::move(object), frames_begun_);
  }
  /// Objects retired and not destroyed yet.
  std::size_t retired_count() const { return retired_.size(); }
  /// Frames whose recording began, and the newest known to be done on the GPU (serials from 1).
  uint64_t frames_begun() const { return frames_begun_; }
  uint64_t frames_completed() const { return frames_completed_; }

  uint64_t frames_presented() const { return frames_presented_; }
  uint32_t swapchain_recreations() const { return recreations_; }

 private:
  static constexpr uint32_t frames_in_flight = 2;
  struct Frame {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore image_available = VK_NULL_HANDLE;
    VkFence in_flight = VK_NULL_HANDLE;
    uint64_t serial = 0;  // the frame last submitted from this slot (0: none)
    bool capture_pending = false;
  };
  void destroy();  // also undoes a partial construction
  void recreate_swapchain();
  void create_attachments();
  void finish_capture(Frame& frame);
  // render's steps, after the image is acquired.
  void record_frame(VkCommandBuffer cmd, Frame& frame, uint32_t image_index, const Scene& scene, const Camera& camera);
  void submit_and_present(Frame& frame, VkCommandBuffer cmd, uint32_t image_index);
  static void on_mouse_button_event(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor_event(GLFWwindow* w, double x, double y);
  static void on_scroll_event(GLFWwindow* w, double dx, double dy);
  static void on_framebuffer_event(GLFWwindow* w, int width, int height);
  static void on_key_event(GLFWwindow* w, int key, int scancode, int action, int mods);
  glm::vec2 window_size() const;

  const Context& context_;
  WindowCreateInfo info_;
  GLFWwindow* window_ = nullptr;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  std::unique_ptr<Swapchain> swapchain_;
  std::unique_ptr<Renderer> renderer_;
  PassAttachments attachments_;
  Frame frames_[frames_in_flight];
  std::vector<VkSemaphore> render_finished_;  // one per swapchain image
  uint32_t frame_index_ = 0;
  bool framebuffer_resized_ = false;
  Camera camera_;
  CameraController controller_;
  const Scene* running_scene_ = nullptr;
  Buffer capture_buffer_;
  bool capture_requested_ = false;
  std::optional<RgbaImage> capture_;
  VkExtent2D capture_extent_{};
  uint64_t frames_presented_ = 0;
  uint64_t frames_begun_ = 0;
  uint64_t frames_completed_ = 0;
  DeletionQueue retired_;
  uint32_t recreations_ = 0;
  bool glfw_ref_ = false;
};

}  // namespace engine
