// Internal: reference-counted glfwInit/glfwTerminate shared by Context and Window.
#pragma once

namespace engine::detail {

/// Initialises GLFW on the first call. \throw std::runtime_error with GLFW's reason
/// (typically: no DISPLAY) when it cannot.
void glfw_acquire();
void glfw_release();

}  // namespace engine::detail
