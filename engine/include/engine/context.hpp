// Vulkan instance + device: the one object every other engine object needs.
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace engine {

#ifdef NDEBUG
inline constexpr bool debug_build = false;
#else
inline constexpr bool debug_build = true;
#endif

struct ContextCreateInfo {
  std::string application_name = "archcollage";
  /// Loads VK_LAYER_KHRONOS_validation and installs a debug-utils messenger that
  /// records every warning and error (see validation_messages()). On by default in debug
  /// builds of the caller; tests always set it. Off costs nothing at start-up.
  bool enable_validation = debug_build;
  /// Case-insensitive substring of the device name to use instead of the automatic
  /// choice (discrete > integrated > virtual > CPU). The app fills it from
  /// `--device NAME` or $ARCHCOLLAGE_DEVICE.
  std::string device_name;
  /// Enables surface/swapchain extensions so a Window can be opened; needs an X or
  /// Wayland display (initialises GLFW). Offscreen rendering never needs it.
  bool enable_presentation = false;
  /// Called (on the thread that made the Vulkan call) with every recorded validation
  /// message, e.g. to print it; also sees messages from destruction, after which the
  /// Context can no longer be asked.
  std::function<void(const std::string&)> on_validation_message;
};

/// What the chosen device offers that the renderer adapts to.
struct DeviceInfo {
  std::string name;
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  VkSampleCountFlagBits max_msaa_samples = VK_SAMPLE_COUNT_1_BIT;  ///< for colour and depth together
  bool wide_lines = false;
  bool large_points = false;
  bool fill_mode_non_solid = false;
  float max_line_width = 1.0f;
  float max_point_size = 1.0f;
};

/// Owns VkInstance, the debug messenger, VkDevice and its graphics queue.
/// \throw std::runtime_error when no Vulkan device exists, when none is suitable
///        (Vulkan 1.3 with dynamic rendering, synchronization2, push descriptors), or when
///        `device_name` matches none (the message lists the available names).
class Context {
 public:
  explicit Context(const ContextCreateInfo& info = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// Names of all Vulkan devices on this machine (creates a throw-away instance).
  static std::vector<std::string> available_device_names();

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical_device() const { return physical_device_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queue_family() const { return queue_family_; }
  const DeviceInfo& device_info() const { return device_info_; }
  bool presentation_enabled() const { return presentation_; }
  bool validation_enabled() const { return validation_ != nullptr; }

  /// Waits until the device is idle (vkDeviceWaitIdle), counted: for
  /// swapchain changes and teardown, never per frame or per edit (retire
  /// replaced objects through a DeletionQueue instead).
  void wait_idle() const;
  /// How many times wait_idle ran.
  std::uint64_t idle_waits() const { return idle_waits_; }

  /// Warnings and errors reported by the validation layer (and the loader) so far.
  std::size_t validation_message_count() const;
  std::vector<std::string> validation_messages() const;
  void clear_validation_messages();

  /// Records commands with `record`, submits them and waits until the GPU is done.
  /// For uploads and readbacks, not for per-frame work.
  void immediate_submit(const std::function<void(VkCommandBuffer)>& record) const;

  /// Index of a memory type with all of `required` among `type_bits`.
  /// \throw std::runtime_error when there is none.
  uint32_t find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const;
  /// Whether some memory type in `type_bits` has all of `flags`.
  bool has_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

  VkFormat depth_format() const { return depth_format_; }

  PFN_vkCmdPushDescriptorSetKHR cmd_push_descriptor_set = nullptr;

 private:
  // The constructor's steps, in order.
  void create_validation_messenger(const ContextCreateInfo& info);
  void choose_physical_device(const ContextCreateInfo& info);
  void read_device_info();
  void create_device();
  void create_upload_resources();
  void release();
 public:
  struct ValidationLog;  ///< internal: the messenger callback's sink
 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_device_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queue_family_ = 0;
  VkCommandPool upload_pool_ = VK_NULL_HANDLE;
  VkCommandBuffer upload_cmd_ = VK_NULL_HANDLE;
  VkFence upload_fence_ = VK_NULL_HANDLE;
  VkPhysicalDeviceMemoryProperties memory_properties_{};
  VkFormat depth_format_ = VK_FORMAT_D32_SFLOAT;
  DeviceInfo device_info_;
  bool presentation_ = false;
  bool glfw_ref_ = false;
  std::unique_ptr<ValidationLog> validation_;
  mutable std::atomic<std::uint64_t> idle_waits_{0};
};

}  // namespace engine
