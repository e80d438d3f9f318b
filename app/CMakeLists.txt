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
