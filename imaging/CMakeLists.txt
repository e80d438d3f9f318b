# imaging: RGBA8 images and their PNG/JPEG encodings (stb). Knows neither
# Vulkan nor meshes; engine, tools-free app rooms and the composer use it.
add_library(imaging src/image.cpp)
target_include_directories(imaging PUBLIC include)
archcollage_warnings(imaging)
