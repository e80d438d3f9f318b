# app: the archcollage program, in rooms (see app/README.md). Each room is a
# target whose link line says what it may use, so a wrong include fails to
# build: base, document and library know neither Vulkan, GLFW nor ImGui;
# gui is the only room that links engine; cli drives the others.
function(archcollage_app_room name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
  add_library(app_${name} ${sources})
  target_include_directories(app_${name} PUBLIC ${name})
  archcollage_warnings(app_${name})
endfunction()

# Values, errors and encodings every room uses (option parsing, base64,
# texture images).
archcollage_app_room(base)
target_link_libraries(app_base PUBLIC tools imaging)

# The composition, its geometry, undo, exports.
archcollage_app_room(document)
target_link_libraries(app_document PUBLIC app_base tools content imaging nlohmann_json::nlohmann_json)

# The SQLite component library: ingest, cut specs, palette filtering,
# where components come from and where an added one goes.
archcollage_app_room(library)
target_link_libraries(app_library PUBLIC app_document app_base tools content SQLite::SQLite3 nlohmann_json::nlohmann_json)

# The composer and its windows, and everything that draws (render, view).
archcollage_app_room(gui)
target_link_libraries(app_gui PUBLIC app_library app_document app_base engine)

# One file per subcommand.
archcollage_app_room(cli)
target_link_libraries(app_cli PUBLIC app_gui app_library app_document app_base)

add_executable(archcollage cli/main.cpp)
target_link_libraries(archcollage PRIVATE app_cli)
# Model imports run in this worker program (tools/isolated_import.hpp).
add_dependencies(archcollage archcollage-import-worker)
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
