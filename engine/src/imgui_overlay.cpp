#include "engine/imgui_overlay.hpp"

#include "vk_check.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <deque>

namespace engine {
namespace {

std::atomic<bool> overlay_exists{false};

// ImGui's default double-click time: the floor the frame-time rule below keeps.
constexpr float kDoubleClickSeconds = 0.30f;

// Dear ImGui 1.86's GLFW backend holds a button down for a frame when it was
// pressed at any moment of it, so two clicks inside one frame (a double click
// while frames are slow) reach ImGui as one. The overlay queues each press
// and release and hands ImGui one change per button per frame, as ImGui's
// later input queue does. One overlay exists at a time, so one queue.
struct ButtonEvents {
  static constexpr int kButtons = 5;  // ImGuiIO::MouseDown's size
  std::array<std::deque<bool>, kButtons> pending;
  std::array<bool, kButtons> down{};
  GLFWmousebuttonfun chained = nullptr;  // the ImGui backend's callback, which chains the window's
};
ButtonEvents button_events;

void queue_mouse_button(GLFWwindow* window, int button, int action, int mods) {
  if (button >= 0 && button < ButtonEvents::kButtons && action != GLFW_REPEAT)
    button_events.pending[button].push_back(action == GLFW_PRESS);
  if (button_events.chained) button_events.chained(window, button, action, mods);
}

void feed_one_button_change_per_frame() {
  ImGuiIO& io = ImGui::GetIO();
  for (int b = 0; b < ButtonEvents::kButtons; ++b) {
    std::deque<bool>& queue = button_events.pending[b];
    while (!queue.empty() && queue.front() == button_events.down[b]) queue.pop_front();  // no change
    if (!queue.empty()) {
      button_events.down[b] = queue.front();
      queue.pop_front();
    }
    io.MouseDown[b] = button_events.down[b];
  }
}

void check_imgui_vk(VkResult result) {
  if (result != VK_SUCCESS) detail::throw_vk_error(result, "Dear ImGui Vulkan backend");
}

}  // namespace

ImGuiOverlay::ImGuiOverlay(const Context& context, Window& window) : context_(context), window_(window) {
  if (overlay_exists.exchange(true)) throw std::logic_error("engine::ImGuiOverlay: only one may exist at a time");
  try {
    VkAttachmentDescription colour{};
    colour.format = window.swapchain().format();
    colour.samples = VK_SAMPLE_COUNT_1_BIT;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // draw over the scene
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    colour.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    colour.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    colour.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    VkSubpassDependency dependency{};
    dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
    dependency.dstSubpass = 0;
    dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo rp{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rp.attachmentCount = 1;
    rp.pAttachments = &colour;
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    rp.dependencyCount = 1;
    rp.pDependencies = &dependency;
    VK_CHECK(vkCreateRenderPass(context.device(), &rp, nullptr, &render_pass_));

    // The backend allocates one combined image sampler (the font atlas); room for a few app textures.
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16};
    VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dp.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    dp.maxSets = 16;
    dp.poolSizeCount = 1;
    dp.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(context.device(), &dp, nullptr, &descriptor_pool_));

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::StyleColorsDark();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to wherever the app was started
    // Installs its callbacks in front of the window's, chaining to them.
    backend_glfw_ = ImGui_ImplGlfw_InitForVulkan(window.glfw_window(), true);
    button_events = {};
    if (backend_glfw_) button_events.chained = glfwSetMouseButtonCallback(window.glfw_window(), queue_mouse_button);
    const auto image_count = uint32_t(window.swapchain().images().size());
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physical_device();
    info.Device = context.device();
    info.QueueFamily = context.queue_family();
    info.Queue = context.queue();
    info.DescriptorPool = descriptor_pool_;
    info.MinImageCount = std::max(2u, image_count);
    info.ImageCount = std::max(2u, image_count);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_imgui_vk;
    backend_vulkan_ = ImGui_ImplVulkan_Init(&info, render_pass_);
    if (!backend_glfw_ || !backend_vulkan_) throw std::runtime_error("Dear ImGui backends failed to initialise");
    context.immediate_submit([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();

    create_framebuffers();
    window.overlay = [this](const OverlayFrame& frame) { draw(frame); };
    window.on_swapchain_recreated = [this](const Window& w) {
      destroy_framebuffers();
      create_framebuffers();
      ImGui_ImplVulkan_SetMinImageCount(std::max(2u, uint32_t(w.swapchain().images().size())));
    };
    window.mouse_captured = [] { return ImGui::GetIO().WantCaptureMouse; };
    window.keyboard_captured = [] { return ImGui::GetIO().WantCaptureKeyboard; };
  } catch (...) {
    release();
    throw;
  }
}

ImGuiOverlay::~ImGuiOverlay() { release(); }

void ImGuiOverlay::release() {
  context_.wait_idle();
  window_.overlay = nullptr;
  window_.on_swapchain_recreated = nullptr;
  window_.mouse_captured = nullptr;
  window_.keyboard_captured = nullptr;
  if (backend_vulkan_) ImGui_ImplVulkan_Shutdown();
  if (backend_glfw_) {
    glfwSetMouseButtonCallback(window_.glfw_window(), button_events.chained);
    ImGui_ImplGlfw_Shutdown();
  }
  backend_vulkan_ = backend_glfw_ = false;
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  destroy_framebuffers();
  if (descriptor_pool_) vkDestroyDescriptorPool(context_.device(), descriptor_pool_, nullptr);
  if (render_pass_) vkDestroyRenderPass(context_.device(), render_pass_, nullptr);
  descriptor_pool_ = VK_NULL_HANDLE;
  render_pass_ = VK_NULL_HANDLE;
  overlay_exists = false;
}

void ImGuiOverlay::create_framebuffers() {
  const Swapchain& swapchain = window_.swapchain();
  for (VkImageView view : swapchain.views()) {
    VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fi.renderPass = render_pass_;
    fi.attachmentCount = 1;
    fi.pAttachments = &view;
    fi.width = swapchain.extent().width;
    fi.height = swapchain.extent().height;
    fi.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(context_.device(), &fi, nullptr, &fb));
    framebuffers_.push_back(fb);
  }
}

void ImGuiOverlay::destroy_framebuffers() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(context_.device(), fb, nullptr);
  framebuffers_.clear();
}

void ImGuiOverlay::draw(const OverlayFrame& frame) {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  feed_one_button_change_per_frame();
  if (input) input();
  // The second click of a double click, handed over two frames after the
  // first, must still count where frames are slow.
  ImGuiIO& io = ImGui::GetIO();
  io.MouseDoubleClickTime = std::max(kDoubleClickSeconds, 2.5f * io.DeltaTime);
  ImGui::NewFrame();
  if (build) build();
  ImGui::Render();
  VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  bi.renderPass = render_pass_;
  bi.framebuffer = framebuffers_.at(frame.image_index);
  bi.renderArea = {{0, 0}, frame.extent};
  vkCmdBeginRenderPass(frame.cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), frame.cmd);
  vkCmdEndRenderPass(frame.cmd);
}

}  // namespace engine
