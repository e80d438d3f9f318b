find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers every test binary shares (paths to the real models, temp folders).
add_library(test_support STATIC support/test_support.cpp)
target_include_directories(test_support PUBLIC support)
target_compile_definitions(test_support PRIVATE
  ARCHCOLLAGE_MODELS_DIR="${ARCHCOLLAGE_MODELS_DIR}"
  ARCHCOLLAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  ARCHCOLLAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_link_libraries(test_support PUBLIC GTest::gtest)

# Labels: "unit" needs no Vulkan device (also run under the sanitizers),
# "render" renders offscreen on any Vulkan device, "gui" needs an X display.
function(archcollage_test_binary name label)
  file(GLOB sources CONFIGURE_DEPENDS ${ARGN})
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE test_support GTest::gtest_main ${ARCHCOLLAGE_TEST_LIBS})
  # Imports run in the worker program when it is built (tools/CMakeLists.txt).
  add_dependencies(${name} archcollage-import-worker)
  archcollage_warnings(${name})
  # Window tests drive real input and frame timing: they run alone, so a
  # parallel test's load cannot starve their frames.
  set(serial FALSE)
  if(label STREQUAL "gui")
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS ${label} TIMEOUT 600 RUN_SERIAL ${serial}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

set(ARCHCOLLAGE_TEST_LIBS tools)
archcollage_test_binary(tools_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
# The atomic writer's file-set move (tools/src/file_set_move.hpp) is tested with a failing rename.
target_include_directories(tools_tests PRIVATE ${PROJECT_SOURCE_DIR}/tools/src)

set(ARCHCOLLAGE_TEST_LIBS content)
archcollage_test_binary(content_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/content/*.cpp)

set(ARCHCOLLAGE_TEST_LIBS engine)
archcollage_test_binary(engine_tests render ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp)
# The engine's private helpers (vk_check.hpp) are tested directly.
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)

# The document and library rooms need no Vulkan device: their tests link neither engine nor gui.
set(ARCHCOLLAGE_TEST_LIBS app_library content imaging)
archcollage_test_binary(app_tests unit ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
set(ARCHCOLLAGE_TEST_LIBS app_cli content)
archcollage_test_binary(cli_tests render ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(TARGET cli_tests)
  target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
endif()
if(TARGET cli_tests)
  target_compile_definitions(cli_tests PRIVATE ARCHCOLLAGE_EXE="$<TARGET_FILE:archcollage>")
  add_dependencies(cli_tests archcollage)
endif()

# The composer tests read back what the GUI saved, so they need the app's document code.
set(ARCHCOLLAGE_TEST_LIBS app_cli)
archcollage_test_binary(gui_tests gui ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
if(TARGET gui_tests)
  target_sources(gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_runner.cpp)
  target_include_directories(gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  target_compile_definitions(gui_tests PRIVATE ARCHCOLLAGE_EXE="$<TARGET_FILE:archcollage>")
  add_dependencies(gui_tests archcollage)
endif()

if(ARCHCOLLAGE_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(BENCH_SOURCES)
    # Not part of "all": CI builds and runs the tests only; make bench builds this.
    add_executable(archcollage_bench EXCLUDE_FROM_ALL ${BENCH_SOURCES} support/test_support.cpp tools/mesh_corpus.cpp)
    target_include_directories(archcollage_bench PRIVATE support tools)
    add_dependencies(archcollage_bench archcollage-import-worker)
    target_compile_definitions(archcollage_bench PRIVATE
      ARCHCOLLAGE_MODELS_DIR="${ARCHCOLLAGE_MODELS_DIR}"
      ARCHCOLLAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      ARCHCOLLAGE_BINARY_DIR="${CMAKE_BINARY_DIR}")
    target_compile_definitions(archcollage_bench PRIVATE ARCHCOLLAGE_EXE="$<TARGET_FILE:archcollage>")
    add_dependencies(archcollage_bench archcollage)
    target_link_libraries(archcollage_bench PRIVATE app_cli benchmark::benchmark GTest::gtest)
    # CGAL's clip is the baseline bench_cut.cpp compares the plane cut with.
    find_package(CGAL REQUIRED)
    target_link_libraries(archcollage_bench PRIVATE CGAL::CGAL)
  endif()
endif()
