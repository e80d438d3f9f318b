#include "glfw_library.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace engine::detail {
namespace {
std::mutex glfw_mutex;
int glfw_users = 0;
std::string last_glfw_error;

void on_glfw_error(int code, const char* description) {
  last_glfw_error = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}
}  // namespace

void glfw_acquire() {
  std::lock_guard lock(glfw_mutex);
  if (glfw_users == 0) {
    glfwSetErrorCallback(on_glfw_error);
    if (glfwInit() != GLFW_TRUE)
      throw std::runtime_error("cannot open a window: GLFW failed to initialise (" + last_glfw_error +
                               "); is DISPLAY set? Headless rendering needs no window.");
    if (glfwVulkanSupported() != GLFW_TRUE) {
      glfwTerminate();
      throw std::runtime_error("cannot open a window: GLFW found no Vulkan loader with surface support");
    }
  }
  ++glfw_users;
}

void glfw_release() {
  std::lock_guard lock(glfw_mutex);
  if (glfw_users > 0 && --glfw_users == 0) glfwTerminate();
}

}  // namespace engine::detail
