#include "engine/context.hpp"

#include "glfw_library.hpp"
#include "vk_check.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>

namespace engine {

struct Context::ValidationLog {
  mutable std::mutex mutex;
  std::vector<std::string> messages;
  std::function<void(const std::string&)> forward;
};

namespace {

constexpr const char* validation_layer_name = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* log = static_cast<Context::ValidationLog*>(user);
  std::string text = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error: " : "warning: ";
  text += data && data->pMessage ? data->pMessage : "(no message)";
  if (log->forward) log->forward(text);
  std::lock_guard lock(log->mutex);
  log->messages.push_back(std::move(text));
  return VK_FALSE;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

int type_rank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

bool has_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

std::vector<VkPhysicalDevice> enumerate_devices(VkInstance instance) {
  return detail::vk_enumerate<VkPhysicalDevice>("vkEnumeratePhysicalDevices", [&](uint32_t* n, VkPhysicalDevice* out) {
    return vkEnumeratePhysicalDevices(instance, n, out);
  });
}

std::vector<VkExtensionProperties> device_extensions(VkPhysicalDevice device) {
  return detail::vk_enumerate<VkExtensionProperties>(
      "vkEnumerateDeviceExtensionProperties", [&](uint32_t* n, VkExtensionProperties* out) {
        return vkEnumerateDeviceExtensionProperties(device, nullptr, n, out);
      });
}

std::string device_name_of(VkPhysicalDevice device) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(device, &props);
  return props.deviceName;
}

std::string join_names(const std::vector<std::string>& names) {
  std::ostringstream out;
  for (std::size_t i = 0; i < names.size(); ++i) out << (i ? ", " : "") << '"' << names[i] << '"';
  return out.str();
}

/// Why a device cannot run the renderer, or nullopt when it can; sets `family`.
std::optional<std::string> unsuitable_reason(VkInstance instance, VkPhysicalDevice device, bool presentation,
                                             uint32_t& family) {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(device, &props);
  if (props.apiVersion < VK_API_VERSION_1_3) return "supports only Vulkan " + std::to_string(VK_API_VERSION_MAJOR(props.apiVersion)) + "." + std::to_string(VK_API_VERSION_MINOR(props.apiVersion)) + " (1.3 needed)";

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  vkGetPhysicalDeviceFeatures2(device, &f2);
  if (!f13.dynamicRendering || !f13.synchronization2) return std::string("lacks dynamic rendering or synchronization2");

  const std::vector<VkExtensionProperties> exts = device_extensions(device);
  if (!has_extension(exts, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) return std::string("lacks VK_KHR_push_descriptor");
  if (presentation && !has_extension(exts, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) return std::string("lacks VK_KHR_swapchain");

  uint32_t qcount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device, &qcount, nullptr);
  std::vector<VkQueueFamilyProperties> queues(qcount);
  vkGetPhysicalDeviceQueueFamilyProperties(device, &qcount, queues.data());
  for (uint32_t i = 0; i < qcount; ++i) {
    if (!(queues[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) continue;
    if (presentation && glfwGetPhysicalDevicePresentationSupport(instance, device, i) != GLFW_TRUE) continue;
    family = i;
    return std::nullopt;
  }
  return std::string(presentation ? "has no graphics queue that can present" : "has no graphics queue");
}

VkInstance create_instance(const ContextCreateInfo& info, bool* portability_out) {
  const auto layers = detail::vk_enumerate<VkLayerProperties>(
      "vkEnumerateInstanceLayerProperties", [](uint32_t* n, VkLayerProperties* out) {
        return vkEnumerateInstanceLayerProperties(n, out);
      });
  const auto available = detail::vk_enumerate<VkExtensionProperties>(
      "vkEnumerateInstanceExtensionProperties", [](uint32_t* n, VkExtensionProperties* out) {
        return vkEnumerateInstanceExtensionProperties(nullptr, n, out);
      });

  std::vector<const char*> extensions;
  std::vector<const char*> enabled_layers;
  if (info.enable_presentation) {
    uint32_t glfw_count = 0;
    const char** glfw_exts = glfwGetRequiredInstanceExtensions(&glfw_count);
    if (!glfw_exts) throw std::runtime_error("GLFW reports no Vulkan surface extensions for this display");
    extensions.assign(glfw_exts, glfw_exts + glfw_count);
  }
  if (info.enable_validation) {
    bool found = std::any_of(layers.begin(), layers.end(), [](const VkLayerProperties& l) {
      return std::strcmp(l.layerName, validation_layer_name) == 0;
    });
    if (!found)
      throw std::runtime_error(
          "validation was requested but VK_LAYER_KHRONOS_validation is not installed "
          "(Debian: apt install vulkan-validationlayers)");
    enabled_layers.push_back(validation_layer_name);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  VkInstanceCreateFlags flags = 0;
  // MoltenVK and other non-conformant drivers only show up when asked for.
  *portability_out = has_extension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
  if (*portability_out) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = info.application_name.c_str();
  app.pEngineName = "archcollage-engine";
  app.apiVersion = VK_API_VERSION_1_3;

  VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ci.flags = flags;
  ci.pApplicationInfo = &app;
  ci.enabledLayerCount = uint32_t(enabled_layers.size());
  ci.ppEnabledLayerNames = enabled_layers.data();
  ci.enabledExtensionCount = uint32_t(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VkResult result = vkCreateInstance(&ci, nullptr, &instance);
  if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
    throw std::runtime_error("no Vulkan device found: no Vulkan 1.3 driver is installed (install mesa-vulkan-drivers for the CPU device lavapipe)");
  VK_CHECK(result);
  return instance;
}

}  // namespace

std::vector<std::string> Context::available_device_names() {
  bool portability = false;
  VkInstance instance = create_instance({}, &portability);
  std::vector<std::string> names;
  try {
    for (VkPhysicalDevice d : enumerate_devices(instance)) names.push_back(device_name_of(d));
  } catch (...) {
    vkDestroyInstance(instance, nullptr);
    throw;
  }
  vkDestroyInstance(instance, nullptr);
  return names;
}

Context::Context(const ContextCreateInfo& info) {
  // Partial construction must not leak: the destructor does not run when the
  // constructor throws, so clean up explicitly.
  try {
    presentation_ = info.enable_presentation;
    if (presentation_) {
      detail::glfw_acquire();
      glfw_ref_ = true;
    }
    bool portability = false;
    instance_ = create_instance(info, &portability);
    if (info.enable_validation) create_validation_messenger(info);
    choose_physical_device(info);
    read_device_info();
    create_device();
    create_upload_resources();
  } catch (...) {
    release();
    throw;
  }
}

void Context::create_validation_messenger(const ContextCreateInfo& info) {
  validation_ = std::make_unique<ValidationLog>();
  validation_->forward = info.on_validation_message;
  auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
  VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                   VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  mi.pfnUserCallback = on_debug_message;
  mi.pUserData = validation_.get();
  VK_CHECK(create_messenger(instance_, &mi, nullptr, &messenger_));
}

// The device named (a substring of its name), else the best kind there is
// (discrete, integrated, virtual, CPU) that can do what the engine needs;
// the error lists every device and why each was passed over.
void Context::choose_physical_device(const ContextCreateInfo& info) {
  std::vector<VkPhysicalDevice> devices = enumerate_devices(instance_);
  if (devices.empty())
    throw std::runtime_error("no Vulkan device found (install a GPU driver, or mesa-vulkan-drivers for the CPU device lavapipe)");

  std::vector<std::string> names;
  for (VkPhysicalDevice d : devices) names.push_back(device_name_of(d));

  struct Candidate {
    VkPhysicalDevice device;
    uint32_t family;
    int rank;
  };
  std::vector<Candidate> candidates;
  std::vector<std::string> rejected;
  const std::string wanted = lower(info.device_name);
  for (std::size_t i = 0; i < devices.size(); ++i) {
    if (!wanted.empty() && lower(names[i]).find(wanted) == std::string::npos) continue;
    uint32_t family = 0;
    if (auto why = unsuitable_reason(instance_, devices[i], presentation_, family)) {
      rejected.push_back(names[i] + " " + *why);
      continue;
    }
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[i], &props);
    candidates.push_back({devices[i], family, type_rank(props.deviceType)});
  }
  if (candidates.empty()) {
    std::string message = wanted.empty() ? "no suitable Vulkan device found"
                                         : "no Vulkan device matches the name \"" + info.device_name + "\"";
    message += "; available devices: " + join_names(names);
    for (const std::string& r : rejected) message += "; " + r;
    throw std::runtime_error(message);
  }
  const Candidate chosen = *std::min_element(candidates.begin(), candidates.end(),
                                             [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
  physical_device_ = chosen.device;
  queue_family_ = chosen.family;
}

// What the chosen device can do: its limits, sample counts and depth format.
void Context::read_device_info() {
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(physical_device_, &props);
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_device_, &supported);
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);

  device_info_.name = props.deviceName;
  device_info_.type = props.deviceType;
  device_info_.wide_lines = supported.wideLines;
  device_info_.large_points = supported.largePoints;
  device_info_.fill_mode_non_solid = supported.fillModeNonSolid;
  device_info_.max_line_width = supported.wideLines ? props.limits.lineWidthRange[1] : 1.0f;
  device_info_.max_point_size = supported.largePoints ? props.limits.pointSizeRange[1] : 1.0f;
  const VkSampleCountFlags counts =
      props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
  for (VkSampleCountFlagBits s : {VK_SAMPLE_COUNT_8_BIT, VK_SAMPLE_COUNT_4_BIT, VK_SAMPLE_COUNT_2_BIT}) {
    if (counts & s) {
      device_info_.max_msaa_samples = s;
      break;
    }
  }

  for (VkFormat f : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT}) {
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(physical_device_, f, &fp);
    if (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
      depth_format_ = f;
      break;
    }
  }
}

// One queue; Vulkan 1.3 dynamic rendering and synchronization2, push
// descriptors, and the optional features the device has.
void Context::create_device() {
  VkPhysicalDeviceFeatures supported;
  vkGetPhysicalDeviceFeatures(physical_device_, &supported);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = queue_family_;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;

  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.dynamicRendering = VK_TRUE;
  f13.synchronization2 = VK_TRUE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f13};
  features.features.wideLines = supported.wideLines;
  features.features.largePoints = supported.largePoints;
  features.features.fillModeNonSolid = supported.fillModeNonSolid;
  features.features.samplerAnisotropy = supported.samplerAnisotropy;

  std::vector<const char*> extensions{VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  if (presentation_) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  if (has_extension(device_extensions(physical_device_), "VK_KHR_portability_subset")) extensions.push_back("VK_KHR_portability_subset");

  VkDeviceCreateInfo di{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  di.queueCreateInfoCount = 1;
  di.pQueueCreateInfos = &qi;
  di.enabledExtensionCount = uint32_t(extensions.size());
  di.ppEnabledExtensionNames = extensions.data();
  VK_CHECK(vkCreateDevice(physical_device_, &di, nullptr, &device_));
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  cmd_push_descriptor_set =
      reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
  if (!cmd_push_descriptor_set) throw std::runtime_error("vkCmdPushDescriptorSetKHR is missing on " + device_info_.name);
}

// The command pool, buffer and fence uploads are recorded and waited on with.
void Context::create_upload_resources() {
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = queue_family_;
  VK_CHECK(vkCreateCommandPool(device_, &pi, nullptr, &upload_pool_));
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = upload_pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &upload_cmd_));
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VK_CHECK(vkCreateFence(device_, &fi, nullptr, &upload_fence_));
}

Context::~Context() { release(); }

void Context::wait_idle() const {
  ++idle_waits_;
  VK_CHECK(vkDeviceWaitIdle(device_));
}

void Context::release() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    if (upload_fence_) vkDestroyFence(device_, upload_fence_, nullptr);
    if (upload_pool_) vkDestroyCommandPool(device_, upload_pool_, nullptr);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy) destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) {
    vkDestroyInstance(instance_, nullptr);
    instance_ = VK_NULL_HANDLE;
  }
  if (glfw_ref_) {
    detail::glfw_release();
    glfw_ref_ = false;
  }
}

std::size_t Context::validation_message_count() const {
  if (!validation_) return 0;
  std::lock_guard lock(validation_->mutex);
  return validation_->messages.size();
}

std::vector<std::string> Context::validation_messages() const {
  if (!validation_) return {};
  std::lock_guard lock(validation_->mutex);
  return validation_->messages;
}

void Context::clear_validation_messages() {
  if (!validation_) return;
  std::lock_guard lock(validation_->mutex);
  validation_->messages.clear();
}

void Context::immediate_submit(const std::function<void(VkCommandBuffer)>& record) const {
  VK_CHECK(vkResetCommandBuffer(upload_cmd_, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(upload_cmd_, &bi));
  record(upload_cmd_);
  VK_CHECK(vkEndCommandBuffer(upload_cmd_));
  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = upload_cmd_;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  VK_CHECK(vkQueueSubmit2(queue_, 1, &si, upload_fence_));
  VK_CHECK(vkWaitForFences(device_, 1, &upload_fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(device_, 1, &upload_fence_));
}

uint32_t Context::find_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_properties_.memoryTypes[i].propertyFlags & required) == required) return i;
  throw std::runtime_error("no Vulkan memory type with the required properties on " + device_info_.name);
}

bool Context::has_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags) return true;
  return false;
}

}  // namespace engine
