#include "gui_tool_context.hpp"

#include <GLFW/glfw3.h>

namespace app {

glm::vec2 ToolContext::viewport() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window.glfw_window(), &w, &h);
  return {float(w), float(h)};
}

}  // namespace app
