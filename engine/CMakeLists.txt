# engine: a small Vulkan renderer. Knows nothing of collages; never includes tools/ or app/.
file(GLOB ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(engine ${ENGINE_SOURCES})
target_include_directories(engine PUBLIC include)
# shaders is public so the benchmark's bare baseline can build its pipeline from the same SPIR-V headers.
target_link_libraries(engine PUBLIC Vulkan::Vulkan glm::glm glfw shaders PkgConfig::IMGUI imaging)
archcollage_warnings(engine)
