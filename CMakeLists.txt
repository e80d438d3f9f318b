cmake_minimum_required(VERSION 3.25)
project(archcollage VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARCHCOLLAGE_TESTS "Build the tests" ON)
option(ARCHCOLLAGE_BENCHMARKS "Build the benchmarks" ON)
option(ARCHCOLLAGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ARCHCOLLAGE_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see the fuzz preset)" OFF)

if(ARCHCOLLAGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ARCHCOLLAGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ARCHCOLLAGE_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  # Everything is instrumented for coverage and checked by the sanitizers;
  # only the fuzz targets link libFuzzer's main.
  # clang 14 leaves C++14 sized deallocation off unless asked (gcc has it on).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -fsized-deallocation)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings for our own code only (targets call archcollage_warnings()).
function(archcollage_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
endfunction()

find_package(Vulkan REQUIRED)
find_package(glfw3 REQUIRED)
find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Where the real test models live (shared/ beside the checkout). Tests that
# need them skip with a printed reason when the folder is absent.
set(ARCHCOLLAGE_MODELS_DIR "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH "Folder of real test models")

add_subdirectory(shaders)
add_subdirectory(imaging)
add_subdirectory(tools)
add_subdirectory(engine)
add_subdirectory(content)
add_subdirectory(app)

if(ARCHCOLLAGE_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ARCHCOLLAGE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
