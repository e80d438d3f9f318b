# app: the archcollage program, the only place where engine and tools meet.
file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(app_core ${APP_SOURCES})
target_include_directories(app_core PUBLIC src)
target_link_libraries(app_core PUBLIC engine tools content nlohmann_json::nlohmann_json SQLite::SQLite3)
archcollage_warnings(app_core)

add_executable(archcollage src/main.cpp)
target_link_libraries(archcollage PRIVATE app_core)
archcollage_warnings(archcollage)

# The built-in component library: the project's own buildings, segmented and
# with thumbnails, written next to the executable so a fresh install has
# full palettes. Thumbnails need a Vulkan device (lavapipe will do); without
# one the library is built without them rather than failing the build.
set(BUILTIN_LIBRARY ${CMAKE_CURRENT_BINARY_DIR}/builtin-library.sqlite)
add_custom_command(
  OUTPUT ${BUILTIN_LIBRARY}
  COMMAND archcollage library build-builtin --out ${BUILTIN_LIBRARY}
          || $<TARGET_FILE:archcollage> library build-builtin --no-thumbnails --out ${BUILTIN_LIBRARY}
  DEPENDS archcollage
  COMMENT "Building the built-in component library"
  VERBATIM)
add_custom_target(builtin_library ALL DEPENDS ${BUILTIN_LIBRARY})
