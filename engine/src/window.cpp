#include "engine/window.hpp"

#include "glfw_library.hpp"
#include "vk_check.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstring>
#include <utility>

namespace engine {
namespace {

Window& self(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(const Context& context, const WindowCreateInfo& info) : context_(context), info_(info) {
  if (!context.presentation_enabled())
    throw std::invalid_argument("engine::Window needs a Context created with enable_presentation = true");
  if (info.width <= 0 || info.height <= 0) throw std::invalid_argument("engine::Window: size must be positive");
  detail::glfw_acquire();
  glfw_ref_ = true;
  try {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_VISIBLE, info.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(info.width, info.height, info.title.c_str(), nullptr, nullptr);
    if (!window_) throw std::runtime_error("cannot create a window (GLFW); is a display available?");
    glfwSetWindowUserPointer(window_, this);
    glfwSetMouseButtonCallback(window_, on_mouse_button_event);
    glfwSetCursorPosCallback(window_, on_cursor_event);
    glfwSetScrollCallback(window_, on_scroll_event);
    glfwSetFramebufferSizeCallback(window_, on_framebuffer_event);
    glfwSetKeyCallback(window_, on_key_event);
    VK_CHECK(glfwCreateWindowSurface(context.instance(), window_, nullptr, &surface_));

    for (Frame& f : frames_) {
      VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
      pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
      pi.queueFamilyIndex = context.queue_family();
      VK_CHECK(vkCreateCommandPool(context.device(), &pi, nullptr, &f.pool));
      VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      ai.commandPool = f.pool;
      ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      ai.commandBufferCount = 1;
      VK_CHECK(vkAllocateCommandBuffers(context.device(), &ai, &f.cmd));
      VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VK_CHECK(vkCreateSemaphore(context.device(), &si, nullptr, &f.image_available));
      VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
      VK_CHECK(vkCreateFence(context.device(), &fi, nullptr, &f.in_flight));
    }
    recreate_swapchain();
  } catch (...) {
    destroy();
    throw;
  }
}

Window::~Window() { destroy(); }

void Window::destroy() {
  VkDevice device = context_.device();
  context_.wait_idle();
  retired_.release_all();
  for (VkSemaphore s : render_finished_) vkDestroySemaphore(device, s, nullptr);
  render_finished_.clear();
  for (Frame& f : frames_) {
    if (f.in_flight) vkDestroyFence(device, f.in_flight, nullptr);
    if (f.image_available) vkDestroySemaphore(device, f.image_available, nullptr);
    if (f.pool) vkDestroyCommandPool(device, f.pool, nullptr);
    f = Frame{};
  }
  attachments_ = {};
  renderer_.reset();
  swapchain_.reset();
  if (surface_) vkDestroySurfaceKHR(context_.instance(), surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  if (window_) glfwDestroyWindow(window_);
  window_ = nullptr;
  if (glfw_ref_) detail::glfw_release();
  glfw_ref_ = false;
}

VkExtent2D Window::extent() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w == 0 || h == 0 || !swapchain_) return {0, 0};
  return swapchain_->extent();
}

glm::vec2 Window::window_size() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return {float(std::max(w, 1)), float(std::max(h, 1))};
}

void Window::recreate_swapchain() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w == 0 || h == 0) return;  // minimised: keep the old one until there is something to show
  context_.wait_idle();
  std::unique_ptr<Swapchain> old = std::move(swapchain_);
  swapchain_ = std::make_unique<Swapchain>(
      context_, SwapchainCreateInfo{.surface = surface_,
                                    .extent = {uint32_t(w), uint32_t(h)},
                                    .vsync = info_.vsync,
                                    .old_swapchain = old ? old->handle() : VK_NULL_HANDLE});
  old.reset();
  if (!renderer_ || renderer_->colour_format() != swapchain_->format()) {
    const VkSampleCountFlagBits samples =
        VkSampleCountFlagBits(std::min<int>(info_.max_samples, context_.device_info().max_msaa_samples));
    renderer_ = std::make_unique<Renderer>(
        context_, RendererCreateInfo{.colour_format = swapchain_->format(), .samples = samples, .frames_in_flight = frames_in_flight});
  }
  create_attachments();
  // Per-image semaphores: a present may still wait on the previous user of an image's semaphore.
  while (render_finished_.size() < swapchain_->images().size()) {
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore s = VK_NULL_HANDLE;
    VK_CHECK(vkCreateSemaphore(context_.device(), &si, nullptr, &s));
    render_finished_.push_back(s);
  }
  framebuffer_resized_ = false;
  ++recreations_;
  if (on_swapchain_recreated) on_swapchain_recreated(*this);
}

void Window::create_attachments() {
  const VkExtent2D e = swapchain_->extent();
  const VkSampleCountFlagBits samples = renderer_->samples();
  attachments_ = make_pass_attachments(context_, e, swapchain_->format(), samples);
}

bool Window::render(const Scene& scene, const Camera& camera) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  if (w == 0 || h == 0) return false;  // minimised
  if (!swapchain_ || framebuffer_resized_ || swapchain_->extent().width != uint32_t(w) ||
      swapchain_->extent().height != uint32_t(h)) {
    recreate_swapchain();
  }

  Frame& frame = frames_[frame_index_];
  VK_CHECK(vkWaitForFences(context_.device(), 1, &frame.in_flight, VK_TRUE, UINT64_MAX));
  frames_completed_ = std::max(frames_completed_, frame.serial);
  retired_.release(frames_completed_);
  finish_capture(frame);

  uint32_t image_index = 0;
  VkResult acquired = vkAcquireNextImageKHR(context_.device(), swapchain_->handle(), UINT64_MAX, frame.image_available,
                                            VK_NULL_HANDLE, &image_index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    recreate_swapchain();
    return false;
  }
  if (acquired != VK_SUBOPTIMAL_KHR) VK_CHECK(acquired);
  // Only now is a submission certain, so only now may the fence be reset.
  VK_CHECK(vkResetFences(context_.device(), 1, &frame.in_flight));
  frame.serial = ++frames_begun_;

  VkCommandBuffer cmd = frame.cmd;
  VK_CHECK(vkResetCommandBuffer(cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record_frame(cmd, frame, image_index, scene, camera);
  VK_CHECK(vkEndCommandBuffer(cmd));
  submit_and_present(frame, cmd, image_index);
  ++frames_presented_;
  return true;
}

// The scene, the overlay and (when asked for) the capture's copy, into the
// acquired image, which is left ready to present.
void Window::record_frame(VkCommandBuffer cmd, Frame& frame, uint32_t image_index, const Scene& scene,
                          const Camera& camera) {
  const VkImage image = swapchain_->images()[image_index];
  const ImageTransition swap_to_colour{.image = image,
                                       .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                       .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                       .src_access = VK_ACCESS_2_NONE,
                                       .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                       .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT};
  // The multisample and depth images are shared by both frames in flight: wait for the
  // previous frame's writes before discarding them.
  ImageTransition ms_to_colour = swap_to_colour;
  ms_to_colour.image = attachments_.multisample ? attachments_.multisample.handle() : VK_NULL_HANDLE;
  ms_to_colour.src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  const ImageTransition depth_to_attachment{
      .image = attachments_.depth.handle(),
      .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
      .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
      .src_stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      .src_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
      .dst_stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
      .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
  if (attachments_.multisample) transition_images(cmd, {swap_to_colour, ms_to_colour, depth_to_attachment});
  else transition_images(cmd, {swap_to_colour, depth_to_attachment});

  FrameAttachments attachments;
  attachments.extent = swapchain_->extent();
  attachments.colour = attachments_.multisample ? attachments_.multisample.view() : swapchain_->views()[image_index];
  attachments.resolve = attachments_.multisample ? swapchain_->views()[image_index] : VK_NULL_HANDLE;
  attachments.depth = attachments_.depth.view();
  attachments.depth_image = attachments_.depth.handle();
  renderer_->record(cmd, frame_index_, attachments, scene, camera, render_options);
  if (overlay) {
    transition_images(cmd, {{.image = image,
                             .old_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                             .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                             .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                             .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                             .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                             .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT}});
    overlay({cmd, image, swapchain_->views()[image_index], image_index, swapchain_->extent(), swapchain_->format()});
  }

  const bool capture = capture_requested_ && swapchain_->transfer_source();
  VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkPipelineStageFlags2 last_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkAccessFlags2 last_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  if (capture) {
    const VkExtent2D e = swapchain_->extent();
    const VkDeviceSize bytes = VkDeviceSize(e.width) * e.height * 4;
    if (!capture_buffer_ || capture_buffer_.size() < bytes)
      capture_buffer_ = Buffer(context_, {.size = bytes, .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT, .host_visible = true});
    transition_images(cmd, {{.image = image,
                             .old_layout = layout,
                             .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             .src_stage = last_stage,
                             .src_access = last_access,
                             .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                             .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT}});
    record_readback(cmd, image, e, capture_buffer_.handle());
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    last_stage = VK_PIPELINE_STAGE_2_COPY_BIT;
    last_access = VK_ACCESS_2_NONE;
    capture_extent_ = e;
    capture_requested_ = false;
    frame.capture_pending = true;
  }
  transition_images(cmd, {{.image = image,
                           .old_layout = layout,
                           .new_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                           .src_stage = last_stage,
                           .src_access = last_access,
                           .dst_stage = VK_PIPELINE_STAGE_2_NONE,
                           .dst_access = VK_ACCESS_2_NONE}});
}

// Submits the frame (waiting for its image, signalling the image's
// semaphore) and presents it; an out-of-date or resized swapchain is made
// again.
void Window::submit_and_present(Frame& frame, VkCommandBuffer cmd, uint32_t image_index) {
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = frame.image_available;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = render_finished_[image_index];
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.waitSemaphoreInfoCount = 1;
  si.pWaitSemaphoreInfos = &wait;
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  si.signalSemaphoreInfoCount = 1;
  si.pSignalSemaphoreInfos = &signal;
  VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &si, frame.in_flight));

  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &render_finished_[image_index];
  const VkSwapchainKHR swapchain = swapchain_->handle();
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain;
  pi.pImageIndices = &image_index;
  const VkResult presented = vkQueuePresentKHR(context_.queue(), &pi);
  frame_index_ = (frame_index_ + 1) % frames_in_flight;
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || framebuffer_resized_) {
    recreate_swapchain();
  } else {
    VK_CHECK(presented);
  }
}

void Window::request_capture() { capture_requested_ = true; }

void Window::finish_capture(Frame& frame) {
  if (!frame.capture_pending) return;
  frame.capture_pending = false;
  RgbaImage image{capture_extent_.width, capture_extent_.height, {}};
  image.pixels.resize(std::size_t(image.width) * image.height * 4);
  std::memcpy(image.pixels.data(), capture_buffer_.mapped(), image.pixels.size());
  if (swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM || swapchain_->format() == VK_FORMAT_B8G8R8A8_SRGB)
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) std::swap(image.pixels[i], image.pixels[i + 2]);
  capture_ = std::move(image);
}

std::optional<RgbaImage> Window::take_capture() {
  // The copy may still be in flight: wait for whichever frame recorded it.
  for (Frame& f : frames_) {
    if (!f.capture_pending) continue;
    VK_CHECK(vkWaitForFences(context_.device(), 1, &f.in_flight, VK_TRUE, UINT64_MAX));
    frames_completed_ = std::max(frames_completed_, f.serial);
    finish_capture(f);
  }
  return std::exchange(capture_, std::nullopt);
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll_events() { glfwPollEvents(); }
void Window::wait_events(double timeout_s) {
  if (timeout_s < 0.0) glfwWaitEvents();
  else glfwWaitEventsTimeout(timeout_s);
}

void Window::run(Scene& scene, const std::function<void(Window&)>& per_frame) {
  running_scene_ = &scene;
  while (!should_close()) {
    poll_events();
    if (per_frame) per_frame(*this);
    if (!render(scene, camera_)) {
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      if (w == 0 || h == 0) wait_events(0.25);  // minimised: sleep until restored
    }
  }
  running_scene_ = nullptr;
  context_.wait_idle();
  frames_completed_ = frames_begun_;
  retired_.release_all();
}

void Window::on_mouse_button_event(GLFWwindow* w, int button, int action, int mods) {
  Window& win = self(w);
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  const glm::vec2 cursor{float(x), float(y)};
  MouseButton b = button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::Middle
                  : button == GLFW_MOUSE_BUTTON_RIGHT ? MouseButton::Right
                                                      : MouseButton::Left;
  const bool pressed = action == GLFW_PRESS;
  // A press inside an overlay must not start a drag; a release always ends one.
  if (!pressed || !win.mouse_captured || !win.mouse_captured())
    win.controller_.button(b, pressed, (mods & GLFW_MOD_SHIFT) != 0, cursor);
  if (win.on_mouse_button) win.on_mouse_button(b, pressed, cursor, mods);
}

void Window::on_cursor_event(GLFWwindow* w, double x, double y) {
  Window& win = self(w);
  win.controller_.cursor_moved(win.camera_, {float(x), float(y)}, win.window_size());
}

void Window::on_scroll_event(GLFWwindow* w, double, double dy) {
  Window& win = self(w);
  if (win.mouse_captured && win.mouse_captured()) return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  win.controller_.scroll(win.camera_, float(dy), {float(x), float(y)}, win.window_size());
}

void Window::on_framebuffer_event(GLFWwindow* w, int, int) { self(w).framebuffer_resized_ = true; }

void Window::on_key_event(GLFWwindow* w, int key, int, int action, int mods) {
  Window& win = self(w);
  const bool captured = win.keyboard_captured && win.keyboard_captured();
  if (action == GLFW_PRESS && !captured) {
    switch (key) {
      case GLFW_KEY_F:
        if (win.running_scene_) win.camera_.frame(win.running_scene_->bounds(), win.aspect());
        break;
      case GLFW_KEY_0: win.camera_.set_preset(ViewPreset::Iso); break;
      case GLFW_KEY_1: win.camera_.set_preset(ViewPreset::Front); break;
      case GLFW_KEY_2: win.camera_.set_preset(ViewPreset::Back); break;
      case GLFW_KEY_3: win.camera_.set_preset(ViewPreset::Right); break;
      case GLFW_KEY_4: win.camera_.set_preset(ViewPreset::Left); break;
      case GLFW_KEY_5: win.camera_.set_preset(ViewPreset::Top); break;
      default: break;
    }
  }
  if (win.on_key) win.on_key(key, action, mods);
}

}  // namespace engine
