# engine: a small Vulkan renderer. Knows nothing of collages; never includes tools/ or app/.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(engine ${ENGINE_SOURCES})
target_include_directories(engine PUBLIC include)
target_link_libraries(engine PUBLIC Vulkan::Vulkan glm::glm glfw PRIVATE shaders)
archcollage_warnings(engine)
